#pragma once

#include <cstddef>
#include <vector>

#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

// The cells of a grid that a beam ended in, and nothing else: all that a ScanMatcher reads of a
// grid (its candidates are hit cells; a cell no beam ended in is never occupied to it). Kept as a
// list, they take a small part of the grid's memory where most tiles are free space only, as
// with a long-range laser; for grids kept only to match against, made whole again when a match
// needs one.
class HitCells {
 public:
  HitCells() = default;
  explicit HitCells(const OccupancyGrid& grid);

  // A grid holding exactly these cells, as they were; every other cell unknown.
  OccupancyGrid ToGrid() const;
  std::size_t size() const { return cells_.size(); }

 private:
  OccupancyGridOptions options_;
  std::vector<CellIndex> cells_;
  std::vector<GridCell> contents_;
};

}  // namespace contextslam::mapping
