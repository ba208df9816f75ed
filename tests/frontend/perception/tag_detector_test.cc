#include "frontend/perception/tag_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "eval/tag_images.h"

namespace contextslam::frontend::perception {
namespace {

// Tag 7 drawn straight from its 10 x 10 cells, 12 px a cell, at (100, 60): the black square
// covers pixels 112..207 and 72..167, so its corners lie on those pixels' outer edges (pixel
// centres at integers, as in the intrinsics: libapriltag's own coordinates are 0.5 px off).
TEST(TagDetectorTest, FindsAnUprightTagAtItsCorners) {
  cv::Mat image(300, 320, CV_8UC1, cv::Scalar(255));
  cv::Mat cells;
  cv::resize(eval::TagCells(7), cells, cv::Size(120, 120), 0, 0, cv::INTER_NEAREST);
  cells.copyTo(image(cv::Rect(100, 60, 120, 120)));
  const auto tags = TagDetector().Detect(image);
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0].id, 7);
  EXPECT_EQ(tags[0].hamming, 0);
  const double left = 111.5, right = 207.5, top = 71.5, bottom = 167.5;
  const std::array<Eigen::Vector2d, 4> expected{Eigen::Vector2d(left, bottom), Eigen::Vector2d(right, bottom),
                                                Eigen::Vector2d(right, top), Eigen::Vector2d(left, top)};
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT((tags[0].corners_px[k] - expected[k]).norm(), 0.25)
        << "corner " << k << " at " << tags[0].corners_px[k].transpose() << ", expected " << expected[k].transpose();
  }
}

TEST(TagDetectorTest, FindsTiltedBlurredTagsWithinAPixelAndTheirPose) {
  eval::TagImageOptions options;
  options.min_side_px = 40;
  CameraIntrinsics camera{options.fx, options.fy, options.cx, options.cy, options.width, options.height};
  const TagDetector detector;
  for (std::uint64_t seed : {1, 2, 3}) {
    const eval::TagImage tag = eval::RenderTagImage(seed, options);
    const auto found = detector.Detect(tag.image, &camera, options.tag_size_m);
    ASSERT_EQ(found.size(), 1u) << "seed " << seed;
    EXPECT_EQ(found[0].id, tag.id);
    for (int k = 0; k < 4; ++k) EXPECT_LT((found[0].corners_px[k] - tag.corners_px[k]).norm(), 0.5) << seed;
    ASSERT_TRUE(found[0].pose);
    EXPECT_LT((found[0].pose->translation_m - tag.translation_m).norm(), 0.03 * tag.translation_m.norm()) << seed;
    const Eigen::AngleAxisd rotation_error(found[0].pose->rotation.transpose() * tag.rotation);
    EXPECT_LT(std::abs(rotation_error.angle()), 5 * M_PI / 180) << seed;
  }
}

TEST(TagDetectorTest, FindsNothingInAnImageWithoutTags) {
  cv::Mat image(200, 200, CV_8UC1, cv::Scalar(128));
  cv::rectangle(image, cv::Rect(50, 50, 80, 80), cv::Scalar(0), cv::FILLED);  // a black square, no code
  EXPECT_TRUE(TagDetector().Detect(image).empty());
}

}  // namespace
}  // namespace contextslam::frontend::perception
