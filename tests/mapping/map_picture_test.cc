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

TEST(MapPictureTest, AMapTooLongIsReducedAndItsThinWallsStayDrawn) {
  // 9000 × 300 cells (450 × 15 m): reduced by 3 to 3000 × 100 pixels. One wall a cell thick along
  // image row 150, an unknown corner in rows 0–2, the rest free.
  GridImage image;
  image.width = 9000;
  image.height = 300;
  const auto at = [&](int row, int column) { return static_cast<std::size_t>(row) * image.width + column; };
  image.pixels.assign(at(image.height, 0), GridImage::kFree);
  for (int c = 0; c < image.width; ++c) image.pixels[at(150, c)] = GridImage::kOccupied;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 300; ++c) image.pixels[at(r, c)] = GridImage::kUnknown;
  }
  const std::string png = RenderMapPng(image, {}, {}, "MAP");  // no descender reaches into the map
  const cv::Mat decoded = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(decoded.empty());
  ASSERT_EQ(decoded.cols, 3000);
  const int top = decoded.rows - 100;  // the map below the header
  int black = 0, white = 0, grey = 0;
  for (int c = 0; c < decoded.cols; ++c) {
    black += decoded.at<std::uint8_t>(top + 50, c) == 0;
    white += decoded.at<std::uint8_t>(top + 10, c) == 255;
    grey += decoded.at<std::uint8_t>(top, c) == 215;
  }
  EXPECT_EQ(black, 3000);  // the wall, a third of a pixel thick, in every column
  EXPECT_EQ(white, 3000);
  EXPECT_EQ(grey, 100);  // unknown where its block holds nothing else
}

}  // namespace
}  // namespace contextslam::mapping
