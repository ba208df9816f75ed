#include "eval/tag_images.h"

#include <gtest/gtest.h>

namespace contextslam::eval {
namespace {

TEST(TagImagesTest, CellsHaveTheWhiteAndBlackRingsAroundTheCode) {
  const cv::Mat cells = TagCells(0);
  ASSERT_EQ(cells.size(), cv::Size(10, 10));
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(cells.at<std::uint8_t>(0, i), 255);
    EXPECT_EQ(cells.at<std::uint8_t>(9, i), 255);
    EXPECT_EQ(cells.at<std::uint8_t>(i, 0), 255);
    EXPECT_EQ(cells.at<std::uint8_t>(i, 9), 255);
  }
  for (int i = 1; i < 9; ++i) {
    EXPECT_EQ(cells.at<std::uint8_t>(1, i), 0);
    EXPECT_EQ(cells.at<std::uint8_t>(8, i), 0);
    EXPECT_EQ(cells.at<std::uint8_t>(i, 1), 0);
    EXPECT_EQ(cells.at<std::uint8_t>(i, 8), 0);
  }
  // Different ids differ in their data bits only.
  const cv::Mat other = TagCells(1);
  EXPECT_GT(cv::countNonZero(cells != other), 0);
  EXPECT_EQ(cv::countNonZero(cells(cv::Rect(0, 0, 10, 2)) != other(cv::Rect(0, 0, 10, 2))), 0);
}

TEST(TagImagesTest, CornersProjectThePoseAndSitOnTheBlackSquaresEdge) {
  TagImageOptions options;
  options.max_blur_sigma_px = 0;
  options.max_noise_sigma = 0;
  options.min_side_px = 80;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const TagImage tag = RenderTagImage(seed, options);
    EXPECT_LE(tag.tilt_rad, options.max_tilt_rad);
    const Eigen::Vector2d centre = (tag.corners_px[0] + tag.corners_px[1] + tag.corners_px[2] + tag.corners_px[3]) / 4;
    // The projected centre is the translation's.
    const Eigen::Vector2d projected(options.fx * tag.translation_m.x() / tag.translation_m.z() + options.cx,
                                    options.fy * tag.translation_m.y() / tag.translation_m.z() + options.cy);
    EXPECT_LT((centre - projected).norm(), 0.2 * tag.side_px) << seed;
    for (int k = 0; k < 4; ++k) {
      // 3 px inside a corner (towards the centre) is the black ring, 3 px outside the white one.
      const Eigen::Vector2d inward = (centre - tag.corners_px[k]).normalized();
      const Eigen::Vector2d in = tag.corners_px[k] + 3 * inward, out = tag.corners_px[k] - 3 * inward;
      const int dark =
          tag.image.at<std::uint8_t>(static_cast<int>(std::lround(in.y())), static_cast<int>(std::lround(in.x())));
      const int light =
          tag.image.at<std::uint8_t>(static_cast<int>(std::lround(out.y())), static_cast<int>(std::lround(out.x())));
      EXPECT_GT(light - dark, 60) << "seed " << seed << " corner " << k;
    }
    // Counter-clockwise in the image (y down): the signed area is negative.
    double area = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& a = tag.corners_px[k];
      const auto& b = tag.corners_px[(k + 1) % 4];
      area += a.x() * b.y() - b.x() * a.y();
    }
    EXPECT_LT(area, 0) << seed;
  }
}

TEST(TagImagesTest, TheSameSeedDrawsTheSameTag) {
  const TagImage a = RenderTagImage(9, {}), b = RenderTagImage(9, {});
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.corners_px[2], b.corners_px[2]);
}

}  // namespace
}  // namespace contextslam::eval
