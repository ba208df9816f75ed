#include "eval/sign_images.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace contextslam::eval {
namespace {

SignImageOptions Options() {
  SignImageOptions options;
  options.entries = {"CEREAL", "TEA", "ICE CREAM", "SOUP", "PASTA"};
  options.min_lines = 2;
  options.max_lines = 4;
  return options;
}

TEST(SignImagesTest, TheSameSeedDrawsTheSameImage) {
  const SignImage a = RenderSignImage(5, Options()), b = RenderSignImage(5, Options());
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  ASSERT_EQ(a.texts.size(), b.texts.size());
  for (std::size_t i = 0; i < a.texts.size(); ++i) EXPECT_EQ(a.texts[i].box, b.texts[i].box);
  EXPECT_GT(cv::norm(a.image, RenderSignImage(6, Options()).image, cv::NORM_L1), 0.0);
}

TEST(SignImagesTest, DrawsDistinctEntriesWithInkInsideTheirBoxes) {
  const SignImageOptions options = Options();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const SignImage sign = RenderSignImage(seed, options);
    ASSERT_EQ(sign.image.size(), cv::Size(640, 480));
    ASSERT_GE(sign.texts.size(), 2u);
    ASSERT_LE(sign.texts.size(), 4u);
    std::set<std::string> texts;
    cv::Mat grey;
    cv::cvtColor(sign.image, grey, cv::COLOR_BGR2GRAY);
    for (const SignText& text : sign.texts) {
      EXPECT_THAT(options.entries, ::testing::Contains(text.text));
      texts.insert(text.text);
      ASSERT_GT(text.box.area(), 0) << seed;
      EXPECT_EQ(text.box & cv::Rect(0, 0, 640, 480), text.box);
      // Text and sign differ by far more than the noise inside the box.
      double low = 0, high = 0;
      cv::minMaxLoc(grey(text.box), &low, &high);
      EXPECT_GT(high - low, 80) << "seed " << seed << " " << text.text;
    }
    EXPECT_EQ(texts.size(), sign.texts.size()) << seed;
  }
}

TEST(SignImagesTest, UsesSeveralDebianFontsAndBothPolarities) {
  EXPECT_GE(DebianSignFonts().size(), 3u);
  std::set<std::string> fonts;
  int light_on_dark = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const SignImage sign = RenderSignImage(seed, Options());
    fonts.insert(sign.font);
    light_on_dark += sign.light_on_dark;
    EXPECT_LE(std::abs(sign.yaw_rad), Options().max_yaw_rad);
  }
  EXPECT_GE(fonts.size(), 3u);
  EXPECT_GT(light_on_dark, 5);
  EXPECT_LT(light_on_dark, 25);
}

}  // namespace
}  // namespace contextslam::eval
