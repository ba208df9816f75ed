#pragma once

#include <opencv2/core/mat.hpp>

#include "search/grid_raster.h"

namespace contextslam::search::testing {

// A 'rows' x 'cols' raster of free cells at 'resolution_m' with the grid origin at (0, 0),
// framed by a one-cell occupied wall: cell (row, col) spans x in [col, col + 1) * resolution.
inline GridRaster Room(int rows, int cols, double resolution_m = 0.05) {
  GridRaster raster;
  raster.resolution_m = resolution_m;
  raster.origin = {0, 0};
  raster.state = cv::Mat1b(rows, cols, static_cast<std::uint8_t>(kFree));
  raster.state.row(0).setTo(kOccupied);
  raster.state.row(rows - 1).setTo(kOccupied);
  raster.state.col(0).setTo(kOccupied);
  raster.state.col(cols - 1).setTo(kOccupied);
  return raster;
}

// Sets the cells of rows [row, row + height) and columns [col, col + width) to 'state'.
inline void Fill(GridRaster* raster, int row, int col, int height, int width, CellState state) {
  raster->state(cv::Rect(col, row, width, height)).setTo(static_cast<std::uint8_t>(state));
}

}  // namespace contextslam::search::testing
