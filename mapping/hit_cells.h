#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

// The cells of a grid that a beam ended in (or of positive log-odds), as they are, and which of
// the others were seen: all that a ScanMatcher reads of a grid (its candidates are hit cells; a
// cell no beam ended in is never occupied to it), and all that a likelihood field of the grid
// reads (which cells are walls, which are known) for any wall threshold of zero log-odds or more.
// The hit cells are kept as a list and the other seen ones (negative log-odds) as a bit per
// cell: a small part of the grid's memory where most tiles are free space only, as with a
// long-range laser. For grids kept only to match against, made a grid again when one is needed.
class HitCells {
 public:
  HitCells() = default;
  explicit HitCells(const OccupancyGrid& grid);

  // A grid holding the hit cells as they were, every other seen cell at kSeenFreeLogOdds, the
  // rest unknown.
  OccupancyGrid ToGrid() const;
  // The hit cells alone, as they were, every other cell unknown: all a scan match needs, made
  // without the seen cells' tiles.
  OccupancyGrid HitGrid() const;
  // Hit cells (and cells of positive log-odds).
  std::size_t size() const { return cells_.size(); }

  // Known and free: below any wall threshold that is not negative, as the seen cells it stands
  // for are.
  static constexpr float kSeenFreeLogOdds = -1.0f;

 private:
  // The seen cells of one grid tile that are not hit cells, a bit per cell, a row per word.
  struct SeenTile {
    int tx = 0;
    int ty = 0;
    std::array<std::uint64_t, OccupancyGrid::kTileSize> rows{};
  };
  static_assert(OccupancyGrid::kTileSize == 64, "a row of seen bits is one 64-bit word");

  OccupancyGridOptions options_;
  std::vector<CellIndex> cells_;
  std::vector<GridCell> contents_;
  std::vector<SeenTile> seen_;
};

}  // namespace contextslam::mapping
