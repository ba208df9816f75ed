#pragma once

#include <opencv2/imgproc.hpp>

#include "search/grid_raster.h"

namespace contextslam::search::testing {

// A raster of 'rows' x 'cols' cells of 'fill', origin at cell (0, 0), 5 cm cells.
inline GridRaster MakeRaster(int rows, int cols, CellState fill) {
  GridRaster raster;
  raster.state = cv::Mat1b(rows, cols, static_cast<std::uint8_t>(fill));
  raster.origin = {0, 0};
  raster.resolution_m = 0.05;
  return raster;
}

// Sets the cells of rows [row0, row1) and columns [col0, col1) to 'state'.
inline void Fill(GridRaster* raster, int row0, int row1, int col0, int col1, CellState state) {
  raster->state(cv::Range(row0, row1), cv::Range(col0, col1)).setTo(static_cast<std::uint8_t>(state));
}

}  // namespace contextslam::search::testing
