#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mapping/occupancy_grid.h"

namespace contextslam::backend {

// A precomputed scan-matching score over a grid's known area (Olson, "Real-time correlative scan
// matching", ICRA 2009): per cell exp(-d² / (2σ²)), d the distance from the cell to the nearest
// occupied cell, so scoring a candidate pose costs one lookup per beam.
//
// Stored by tiles of the grid's size, like the grid itself: a tile with nothing to hold (every
// cell unknown, and, when unknown cells keep values, no wall within the kernel's reach) is not
// stored at all, so the field takes memory for the area seen, not for its bounding box (a
// building's corridors seen by a long-range laser fill a fraction of it).
class LikelihoodField {
 public:
  // What an unknown cell holds. kUnknownIsMinusOne: −1, nothing else (the searches skip it).
  // kUnknownKeepsValue: −1 − v, v the cell's value as if it were known: still negative, so the
  // searches still skip it, while a smooth alignment that reads across a wall into the unseen
  // space behind it finds the value there (see UnknownValue), to a float's precision between 1
  // and 2 (1.2e-7).
  enum class Unknown { kUnknownIsMinusOne, kUnknownKeepsValue };

  LikelihoodField() = default;  // empty: every lookup is unknown
  // From 'grid' over its known bounds: cells above 'occupied_log_odds' are obstacles; 'sigma_m'
  // sets the kernel.
  LikelihoodField(const mapping::OccupancyGrid& grid, double occupied_log_odds, double sigma_m,
                  Unknown unknown = Unknown::kUnknownIsMinusOne);

  // The same cells (and cells - 1 more below in x and y), each holding the largest value of the
  // 'cells' × 'cells' block from it up (x to x + cells - 1, y to y + cells - 1), unknown only
  // where the whole block is: a point's value here bounds its value under every shift by 0 to
  // cells - 1 cells, the bound a search on a coarse lattice of that step needs (Olson 2009's
  // multi-resolution search).
  LikelihoodField MaxPooled(int cells) const;
  // This field taken as MaxPooled(cells) of another, pooled again to MaxPooled(2 · cells) of
  // that one, from two lookups per cell and direction (a pyramid built level by level).
  LikelihoodField MaxPooledDoubled(int cells) const;

  // Score at world point 'p', or a negative value where the grid knows nothing (never observed,
  // or outside): such beams neither support nor contradict a pose.
  float At(const Eigen::Vector2d& p) const {
    const Eigen::Vector2i cell = CellOf(p);
    return ValueOfCell(cell.x(), cell.y());
  }

  bool empty() const { return width_ == 0; }
  double resolution() const { return 1.0 / inverse_resolution_; }

  // The same lookup in two steps, for searches that shift many points by whole cells: the cell
  // (field coordinates) holding 'p', and the value of a cell, negative outside or unknown.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() * inverse_resolution_)) - min_x_,
            static_cast<int>(std::floor(p.y() * inverse_resolution_)) - min_y_};
  }
  float ValueOfCell(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1.0f;
    const Tile* tile = TileAt(x, y);
    return tile == nullptr ? -1.0f : (*tile)[Offset(x, y)];
  }
  // Cells x0 … x1 of field row y as consecutive values, for searches that sum a run of cells
  // without a lookup per cell; null when the run leaves the field or crosses a tile border (read
  // those cell by cell).
  const float* RowSpan(int x0, int x1, int y) const {
    if (x0 < 0 || y < 0 || x1 >= width_ || y >= height_ ||
        StoredColumn(x0) >> kTileLog2 != StoredColumn(x1) >> kTileLog2)
      return nullptr;
    const Tile* tile = TileAt(x0, y);
    return tile == nullptr ? kUnknownRow.data() : tile->data() + Offset(x0, y);
  }
  // Field coordinates run over width() × height() cells.
  int width() const { return width_; }
  int height() const { return height_; }

  // The value v of a stored cell value: itself when known; for an unknown cell of a field built
  // with kUnknownKeepsValue, the value it holds behind its sign (0 for one that is only −1).
  static float UnknownValue(float stored) { return stored >= 0.0f ? stored : -1.0f - stored; }

  // Tiles stored, for memory accounting.
  std::size_t TileCount() const;

 private:
  static constexpr int kTileLog2 = mapping::OccupancyGrid::kTileSizeLog2;
  static constexpr int kTile = mapping::OccupancyGrid::kTileSize;
  using Tile = std::array<float, kTile * kTile>;
  static const std::array<float, kTile> kUnknownRow;

  // Tiles are aligned to the grid's: stored column / row = field coordinate + origin offset.
  int StoredColumn(int x) const { return x + offset_x_; }
  int StoredRow(int y) const { return y + offset_y_; }
  const Tile* TileAt(int x, int y) const {
    return tiles_[static_cast<std::size_t>(StoredRow(y) >> kTileLog2) * tiles_wide_ + (StoredColumn(x) >> kTileLog2)]
        .get();
  }
  int Offset(int x, int y) const { return (StoredRow(y) & (kTile - 1)) * kTile + (StoredColumn(x) & (kTile - 1)); }
  // An empty field over the cells min … min + size − 1 (field cell 0 is cell 'min'), tiles unset.
  void Reset(int min_x, int min_y, int width, int height);
  // Each cell the largest value at it and 'offsets' cells up (increasing, the first 0).
  LikelihoodField PooledOver(const std::vector<int>& offsets) const;

  double inverse_resolution_ = 20.0;
  int min_x_ = 0;  // grid cell of field cell (0, 0)
  int min_y_ = 0;
  int width_ = 0;
  int height_ = 0;
  int offset_x_ = 0;  // field coordinate to stored column: the grid tile border falls on a multiple of kTile
  int offset_y_ = 0;
  int tiles_wide_ = 0;
  int tiles_high_ = 0;
  std::vector<std::shared_ptr<const Tile>> tiles_;  // row-major; null: every cell unknown (−1)
};

}  // namespace contextslam::backend
