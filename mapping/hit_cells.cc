#include "mapping/hit_cells.h"

namespace contextslam::mapping {

HitCells::HitCells(const OccupancyGrid& grid) : options_(grid.options()) {
  grid.ForEachHitCell([&](const CellIndex& cell, const GridCell& content) {
    cells_.push_back(cell);
    contents_.push_back(content);
  });
  cells_.shrink_to_fit();
  contents_.shrink_to_fit();
}

OccupancyGrid HitCells::ToGrid() const {
  OccupancyGrid grid(options_);
  for (std::size_t i = 0; i < cells_.size(); ++i) grid.SetCell(cells_[i], contents_[i]);
  return grid;
}

}  // namespace contextslam::mapping
