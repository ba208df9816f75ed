#include "frontend/perception/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend::perception {
namespace {

using ::testing::HasSubstr;

TEST(ImageIoTest, ReadsAColourImageAsBgr) {
  testing::TempDir dir;
  cv::Mat grey(4, 6, CV_8UC1, cv::Scalar(77));
  ASSERT_TRUE(cv::imwrite(dir.File("g.png"), grey));
  const auto read = ReadColourImage(dir.File("g.png"));
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read.value().type(), CV_8UC3);
  EXPECT_EQ(read.value().at<cv::Vec3b>(2, 3), cv::Vec3b(77, 77, 77));
}

TEST(ImageIoTest, ReadsSixteenBitDepthInMillimetres) {
  testing::TempDir dir;
  cv::Mat depth(3, 3, CV_16UC1, cv::Scalar(1500));
  ASSERT_TRUE(cv::imwrite(dir.File("d.png"), depth));
  const auto read = ReadDepthImage(dir.File("d.png"));
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read.value().at<std::uint16_t>(1, 1), 1500);
}

TEST(ImageIoTest, MissingCorruptOrWrongKindImagesAreClearErrors) {
  testing::TempDir dir;
  const auto missing = ReadColourImage(dir.File("none.png"));
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().ToString(), HasSubstr("none.png: no such file"));
  const auto corrupt = ReadColourImage(dir.Write("bad.png", "\x89PNG\r\n\x1a\n truncated"));
  ASSERT_FALSE(corrupt.ok());
  EXPECT_THAT(corrupt.error().ToString(), HasSubstr("bad.png: not a readable image"));
  ASSERT_TRUE(cv::imwrite(dir.File("eight.png"), cv::Mat(3, 3, CV_8UC1, cv::Scalar(9))));
  const auto eight_bit = ReadDepthImage(dir.File("eight.png"));
  ASSERT_FALSE(eight_bit.ok());
  EXPECT_THAT(eight_bit.error().ToString(), HasSubstr("16-bit single-channel"));
}

}  // namespace
}  // namespace contextslam::frontend::perception
