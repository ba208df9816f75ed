#include "mapping/map_picture.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace contextslam::mapping {
namespace {

TEST(MapPictureTest, DrawsTheTrajectoryInItsColourOverTheMap) {
  OccupancyGrid grid;
  for (int x = 0; x < 100; ++x) {
    for (int y = 0; y < 60; ++y) grid.AddLogOdds({x, y}, -3.0f);
  }
  const GridImage image = RenderGridImage(grid, {});
  const std::vector<frontend::Pose2> line = {frontend::Pose2(0.5, 1.5, 0.0), frontend::Pose2(4.5, 1.5, 0.0)};
  const std::string png = RenderMapPng(image, {{line, {255, 0, 0}, "path"}}, {}, "test");
  const cv::Mat decoded = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(decoded.empty());
  // Somewhere along the line's middle there is a pure red pixel (BGR order), nowhere else.
  int red = 0;
  for (int r = 0; r < decoded.rows; ++r) {
    for (int c = 0; c < decoded.cols; ++c) {
      const auto p = decoded.at<cv::Vec3b>(r, c);
      if (p[2] > 200 && p[1] < 60 && p[0] < 60) ++red;
    }
  }
  EXPECT_GT(red, 50);
  EXPECT_GT(decoded.cols, image.width);  // small maps are enlarged
}

}  // namespace
}  // namespace contextslam::mapping
