// End-to-end: `contextslam tags` on a generated tag image.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "eval/tag_images.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using testing::RunContextslam;

TEST(TagsCommandTest, PrintsTheTagsIdCornersAndPoseAsJson) {
  testing::TempDir dir;
  eval::TagImageOptions options;
  options.min_side_px = 50;
  const eval::TagImage tag = eval::RenderTagImage(3, options);
  ASSERT_TRUE(cv::imwrite(dir.File("tag.png"), tag.image));
  const std::string intrinsics =
      dir.Write("k.yaml", "fx: 500\nfy: 500\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n");
  const auto run =
      RunContextslam("tags " + dir.File("tag.png") + " --tag-size 0.1 --intrinsics " + intrinsics + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json["id"], tag.id);
  EXPECT_GT(json["decision_margin"].get<double>(), 20);
  ASSERT_EQ(json["corners"].size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(json["corners"][k][0].get<double>(), tag.corners_px[k].x(), 1.0);
    EXPECT_NEAR(json["corners"][k][1].get<double>(), tag.corners_px[k].y(), 1.0);
  }
  ASSERT_TRUE(json.contains("pose"));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(json["pose"]["translation_m"][i].get<double>(), tag.translation_m[i], 0.03 * tag.translation_m.norm());
  }
}

TEST(TagsCommandTest, MissingImagesAndHalfPoseOptionsAreErrors) {
  testing::TempDir dir;
  auto run = RunContextslam("tags " + dir.File("none.png"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("none.png: no such file"));
  ASSERT_TRUE(cv::imwrite(dir.File("grey.png"), cv::Mat(50, 50, CV_8UC1, cv::Scalar(128))));
  run = RunContextslam("tags " + dir.File("grey.png") + " --tag-size 0.1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("both --tag-size and --intrinsics"));
  run = RunContextslam("tags " + dir.File("grey.png") + " --tag-size 0.1 --intrinsics " + dir.Write("k.yaml", "[1, 2"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("k.yaml"));
  run = RunContextslam("tags " + dir.File("grey.png") + " --json");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.output, "");
}

}  // namespace
}  // namespace contextslam::apps
