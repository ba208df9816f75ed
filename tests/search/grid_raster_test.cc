#include "search/grid_raster.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace contextslam::search {
namespace {

TEST(GridRaster, EmptyGridIsAllUnknown) {
  const GridRaster raster = RasterizeGrid(mapping::OccupancyGrid());
  ASSERT_GT(raster.rows(), 0);
  EXPECT_EQ(raster.At(0, 0), kUnknown);
  EXPECT_EQ(cv::countNonZero(raster.state != kUnknown), 0);
}

TEST(GridRaster, ThresholdsCellsAndKeepsTheirPlace) {
  mapping::OccupancyGrid grid;       // 5 cm cells
  grid.AddLogOdds({10, 20}, 2.0f);   // occupied
  grid.AddLogOdds({11, 20}, -2.0f);  // free
  grid.AddLogOdds({12, 20}, 0.2f);   // too uncertain: unknown
  grid.AddLogOdds({10, 25}, -1.0f);  // free, five rows up
  RasterOptions options;
  options.margin_cells = 3;
  options.free_gap_cells = 0;  // thresholds alone here
  options.free_hole_max_cells = 0;
  const GridRaster raster = RasterizeGrid(grid, options);
  EXPECT_EQ(raster.origin.x, 10 - 3);
  EXPECT_EQ(raster.origin.y, 20 - 3);
  EXPECT_EQ(raster.cols(), 3 + 3 + 3);  // cells 10..12 and the margins
  EXPECT_EQ(raster.rows(), 6 + 3 + 3);  // cells 20..25 and the margins
  int row = 0, col = 0;
  raster.ToPixel(grid.CellCenter({10, 20}), &row, &col);
  EXPECT_EQ(row, 3);
  EXPECT_EQ(col, 3);
  EXPECT_EQ(raster.At(row, col), kOccupied);
  EXPECT_EQ(raster.At(row, col + 1), kFree);
  EXPECT_EQ(raster.At(row, col + 2), kUnknown);
  EXPECT_EQ(raster.At(row + 5, col), kFree);
  EXPECT_EQ(raster.At(row + 1, col), kUnknown);
  EXPECT_TRUE(raster.Center(row, col).isApprox(grid.CellCenter({10, 20})));
  EXPECT_EQ(raster.At(-1, 0), kUnknown);     // outside
  raster.ToPixel({-0.01, 0.0}, &row, &col);  // floor, not truncation, for negative metres
  EXPECT_EQ(col, -1 - raster.origin.x);
}

// Free rows two cells apart, as far beams leave them: the cells between are floor, not
// frontiers; an unknown pocket bordered by walls (a shelf's inside) stays unknown, and so does
// the open unknown beyond the free area.
TEST(GridRaster, FillsTheFloorBetweenFarBeamsButNotTheUnknownBeyond) {
  GridRaster raster;
  raster.state = cv::Mat1b(40, 40, static_cast<std::uint8_t>(kUnknown));
  for (int r = 5; r <= 25; r += 3) raster.state.row(r).colRange(5, 30).setTo(static_cast<std::uint8_t>(kFree));
  for (int c = 5; c < 30; ++c) raster.state(4, c) = raster.state(26, c) = kFree;
  // A walled pocket: occupied outline, unknown inside, in the free area's middle column band.
  cv::rectangle(raster.state, cv::Rect(14, 10, 6, 6), cv::Scalar(kOccupied), 1);
  raster.state(cv::Rect(15, 11, 4, 4)).setTo(static_cast<std::uint8_t>(kUnknown));
  FillUnseenFloor(&raster, 2, 200);
  EXPECT_EQ(raster.At(6, 10), kFree);  // between two free rows
  EXPECT_EQ(raster.At(7, 25), kFree);
  EXPECT_EQ(raster.At(12, 16), kUnknown);  // inside the walls
  EXPECT_EQ(raster.At(15, 35), kUnknown);  // beyond the free area's end
  EXPECT_EQ(raster.At(35, 10), kUnknown);  // beyond its side
  EXPECT_EQ(raster.At(10, 14), kOccupied);
}

}  // namespace
}  // namespace contextslam::search
