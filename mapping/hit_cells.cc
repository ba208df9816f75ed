#include "mapping/hit_cells.h"

namespace contextslam::mapping {

HitCells::HitCells(const OccupancyGrid& grid) : options_(grid.options()) {
  // Cells come tile by tile, so a tile's seen cells are consecutive.
  grid.ForEachKnownCell([&](const CellIndex& cell, const GridCell& content) {
    if (content.hits > 0 || content.log_odds > 0.0f) {
      cells_.push_back(cell);
      contents_.push_back(content);
      return;
    }
    const int tx = OccupancyGrid::TileOf(cell.x), ty = OccupancyGrid::TileOf(cell.y);
    if (seen_.empty() || seen_.back().tx != tx || seen_.back().ty != ty) seen_.push_back({tx, ty, {}});
    seen_.back().rows[OccupancyGrid::OffsetInTile(cell.y)] |= std::uint64_t{1} << OccupancyGrid::OffsetInTile(cell.x);
  });
  cells_.shrink_to_fit();
  contents_.shrink_to_fit();
  seen_.shrink_to_fit();
}

OccupancyGrid HitCells::ToGrid() const {
  OccupancyGrid grid(options_);
  GridCell seen;
  seen.log_odds = kSeenFreeLogOdds;
  constexpr int kTile = OccupancyGrid::kTileSize;
  for (const SeenTile& tile : seen_) {
    for (int j = 0; j < kTile; ++j) {
      for (std::uint64_t bits = tile.rows[j]; bits != 0; bits &= bits - 1) {
        grid.SetCell({tile.tx * kTile + __builtin_ctzll(bits), tile.ty * kTile + j}, seen);
      }
    }
  }
  for (std::size_t i = 0; i < cells_.size(); ++i) grid.SetCell(cells_[i], contents_[i]);
  return grid;
}

OccupancyGrid HitCells::HitGrid() const {
  OccupancyGrid grid(options_);
  for (std::size_t i = 0; i < cells_.size(); ++i) grid.SetCell(cells_[i], contents_[i]);
  return grid;
}

}  // namespace contextslam::mapping
