#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "mapping/occupancy_grid.h"

namespace contextslam::search {

// What the search stack knows of a cell.
enum CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

struct RasterOptions {
  // A cell is occupied above this log-odds (p ≈ 0.6), free below its negative, unknown between
  // (never seen, or seen hit and missed about equally often).
  double occupied_log_odds = 0.4;
  double free_log_odds = -0.4;
  // Unknown cells added around the known part, so that frontiers at its edge have neighbours.
  int margin_cells = 2;
  // Far from the laser, beams pass a few cells apart and leave the floor between them unseen:
  // unknown cells in gaps of free space up to this wide (a morphological closing of the free
  // cells), and unknown holes of up to this many cells bordered mostly by free cells, are free.
  // Otherwise they are frontiers that are not, and obstacles to the planner.
  int free_gap_cells = 2;
  int free_hole_max_cells = 200;
};

// A dense picture of an occupancy grid's known part, for OpenCV. Row r, column c is grid cell
// (origin.x + c, origin.y + r): rows grow with y (flip it to draw north up).
struct GridRaster {
  cv::Mat1b state;  // CellState per cell
  mapping::CellIndex origin;
  double resolution_m = 0.05;

  int rows() const { return state.rows; }
  int cols() const { return state.cols; }
  bool Contains(int row, int col) const { return row >= 0 && col >= 0 && row < state.rows && col < state.cols; }
  CellState At(int row, int col) const {
    return Contains(row, col) ? static_cast<CellState>(state(row, col)) : kUnknown;
  }
  // The centre of pixel (row, col) in the grid's frame, metres.
  Eigen::Vector2d Center(int row, int col) const {
    return {(origin.x + col + 0.5) * resolution_m, (origin.y + row + 0.5) * resolution_m};
  }
  // The pixel holding point 'p' (metres); it may lie outside the raster (see Contains).
  void ToPixel(const Eigen::Vector2d& p, int* row, int* col) const;
};

GridRaster RasterizeGrid(const mapping::OccupancyGrid& grid, const RasterOptions& options = {});

// The gap and hole filling of RasterizeGrid (RasterOptions::free_gap_cells, free_hole_max_cells).
void FillUnseenFloor(GridRaster* raster, int gap_cells, int hole_max_cells);

}  // namespace contextslam::search
