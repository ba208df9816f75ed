#include "search/grid_raster.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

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

}  // namespace
}  // namespace contextslam::search
