#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace contextslam::mapping {

// Integer coordinates of a grid cell. Cell (i, j) covers the world square
// [i·r, (i+1)·r) × [j·r, (j+1)·r) for resolution r, so indices are global and never shift when
// the grid grows.
struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

// An inclusive rectangle of cells.
struct CellBox {
  CellIndex min;
  CellIndex max;
  bool empty = true;
  int Width() const { return empty ? 0 : max.x - min.x + 1; }
  int Height() const { return empty ? 0 : max.y - min.y + 1; }
};

// One cell: occupancy in log-odds (0 = unknown), and where in the cell the beams that ended in
// it hit on average (GMapping keeps the same; scan matching against it is more precise than
// against cell centres).
struct GridCell {
  float log_odds = 0.0f;
  std::uint16_t hits = 0;
  // Mean hit point relative to the cell centre, in units of resolution / kHitOffsetScale.
  std::int8_t hit_dx = 0;
  std::int8_t hit_dy = 0;
  static constexpr float kHitOffsetScale = 254.0f;
};

struct OccupancyGridOptions {
  double resolution_m = 0.05;
  // Log-odds added when a beam ends in a cell (p = 0.7) and when it passes through (p = 0.4).
  double log_odds_hit = 0.847;
  double log_odds_miss = -0.405;
  // Clamp, so that a cell seen often can still change when the world does (p ≈ 0.007 .. 0.993).
  double log_odds_min = -5.0;
  double log_odds_max = 5.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A 2D occupancy grid in log-odds (0 = unknown) that grows as needed and is built for a particle
// filter: cells live in square tiles held by shared pointers, copying a grid copies only the
// pointers (O(number of tiles)), and a tile is copied the first time a grid that shares it is
// written (copy on write). Particles thus share every tile they have not changed.
class OccupancyGrid {
 public:
  static constexpr int kTileSizeLog2 = 6;
  static constexpr int kTileSize = 1 << kTileSizeLog2;  // 64 × 64 cells

  explicit OccupancyGrid(const OccupancyGridOptions& options = {});

  double resolution() const { return options_.resolution_m; }
  const OccupancyGridOptions& options() const { return options_; }

  // The cell that holds world point 'p' (metres).
  CellIndex WorldToCell(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() * inverse_resolution_)),
            static_cast<int>(std::floor(p.y() * inverse_resolution_))};
  }
  // The world position (metres) of the centre of 'cell'.
  Eigen::Vector2d CellCenter(const CellIndex& cell) const;

  // Log-odds of 'cell'; 0 for cells never written.
  float LogOdds(const CellIndex& cell) const { return Cell(cell).log_odds; }
  // Occupancy probability of 'cell'; 0.5 for cells never written.
  double Probability(const CellIndex& cell) const;
  bool IsKnown(const CellIndex& cell) const { return LogOdds(cell) != 0.0f; }

  // The cell's content; a default cell for cells never written.
  const GridCell& Cell(const CellIndex& cell) const {
    const long slot = TileSlot(TileOf(cell.x), TileOf(cell.y));
    if (slot < 0 || !tiles_[slot]) return kUnknownCell;
    return tiles_[slot]->cells[OffsetInTile(cell.y) * kTileSize + OffsetInTile(cell.x)];
  }

  // Whether a cell can be a scan matcher's hit: hit at least once and of positive log-odds
  // (occupied at the matcher's default threshold).
  static bool IsHitAndPositive(const GridCell& cell) { return cell.hits > 0 && cell.log_odds > 0.0f; }

  // A square of kTileSize² cells, row-major, and per row one bit per cell (bit i of row j for
  // cell (i, j)) that says IsHitAndPositive: a kernel search reads these bits instead of
  // testing each cell, most of which are free or unknown.
  struct Tile {
    std::array<GridCell, kTileSize * kTileSize> cells;
    std::array<std::uint64_t, kTileSize> hit_and_positive_rows{};
  };
  static_assert(kTileSize == 64, "a row of hit bits is one 64-bit word");

  // The tile at tile coordinates (tx, ty), or null when it was never written. For loops that
  // stay inside one tile.
  const Tile* FindTile(int tx, int ty) const {
    const long slot = TileSlot(tx, ty);
    return slot < 0 ? nullptr : tiles_[slot].get();
  }
  // The hit bits (see Tile) of the 64 cells (x0, y) … (x0 + 63, y), bit i for cell x0 + i, read
  // from the one or two tiles they lie in; 0 for cells of tiles never written.
  std::uint64_t HitBitsFrom(int x0, int y) const {
    const int tx = TileOf(x0), ty = TileOf(y), ox = OffsetInTile(x0), oy = OffsetInTile(y);
    std::uint64_t bits = 0;
    if (const Tile* tile = FindTile(tx, ty)) bits = tile->hit_and_positive_rows[oy] >> ox;
    if (ox != 0) {
      if (const Tile* next = FindTile(tx + 1, ty)) bits |= next->hit_and_positive_rows[oy] << (kTileSize - ox);
    }
    return bits;
  }
  // Tile coordinate of a cell index (floor division, right for negative indices too) and the
  // index's offset inside its tile.
  static int TileOf(int cell) { return cell >> kTileSizeLog2; }
  static int OffsetInTile(int cell) { return cell & (kTileSize - 1); }

  // Adds 'delta' to the log-odds of 'cell', clamped to the options' bounds; grows the grid and
  // copies a shared tile first.
  void AddLogOdds(const CellIndex& cell, float delta);

  // The tile written last by a run of AddLogOdds calls, so that runs of cells in one tile, as
  // along a ray, skip the tile lookup. Use one cursor per run of writes, with no copy of the grid
  // in between (a copy shares the tile again, and the next write must copy it).
  struct WriteCursor {
    int tx = 0;
    int ty = 0;
    Tile* tile = nullptr;
  };
  // AddLogOdds through 'cursor'.
  void AddLogOdds(const CellIndex& cell, float delta, WriteCursor* cursor) {
    const int cell_tx = TileOf(cell.x), cell_ty = TileOf(cell.y);
    if (cursor->tile == nullptr || cell_tx != cursor->tx || cell_ty != cursor->ty) {
      *cursor = {cell_tx, cell_ty, &MutableTile(cell_tx, cell_ty)};
    }
    const int ox = OffsetInTile(cell.x), oy = OffsetInTile(cell.y);
    GridCell& content = cursor->tile->cells[oy * kTileSize + ox];
    content.log_odds = std::clamp(content.log_odds + delta, log_odds_min_, log_odds_max_);
    if (delta < 0.0f) {
      // A miss (most writes: every cell a beam passes) can only clear the hit bit, and only of a
      // cell it leaves at or below zero; testing first spares the store.
      std::uint64_t& row = cursor->tile->hit_and_positive_rows[oy];
      const std::uint64_t bit = std::uint64_t{1} << ox;
      if ((row & bit) != 0 && !(content.log_odds > 0.0f)) row &= ~bit;
    } else {
      SetHitBit(cursor->tile, ox, oy);
    }
  }

  // Records a beam ending at world point 'hit' (metres): the hit log-odds are added to its cell
  // and the point joins the cell's mean hit point (a running mean over at most kMaxHitsInMean).
  void AddHit(const Eigen::Vector2d& hit);
  static constexpr std::uint16_t kMaxHitsInMean = 64;

  // World position of the mean hit point of 'cell' (its centre when nothing hit it), whose
  // content is 'content'.
  Eigen::Vector2d MeanHitPoint(const CellIndex& cell, const GridCell& content) const {
    const double unit = options_.resolution_m / GridCell::kHitOffsetScale;
    return {(cell.x + 0.5) * options_.resolution_m + content.hit_dx * unit,
            (cell.y + 0.5) * options_.resolution_m + content.hit_dy * unit};
  }
  Eigen::Vector2d MeanHitPoint(const CellIndex& cell) const { return MeanHitPoint(cell, Cell(cell)); }

  // The smallest box holding every cell with non-zero log-odds.
  CellBox KnownBounds() const;

  // Sets the whole content of 'cell' (log-odds taken as they are); grows the grid and copies a
  // shared tile first.
  void SetCell(const CellIndex& cell, const GridCell& content);
  // Calls visit(cell, content) for every cell a beam ended in (hits > 0), tile by tile.
  template <typename Visit>
  void ForEachHitCell(Visit&& visit) const {
    ForEachStoredCell([&](const CellIndex& cell, const GridCell& content) {
      if (content.hits > 0) visit(cell, content);
    });
  }

  // Calls visit(cell, content) for every known cell (non-zero log-odds), tile by tile.
  template <typename Visit>
  void ForEachKnownCell(Visit&& visit) const {
    ForEachStoredCell([&](const CellIndex& cell, const GridCell& content) {
      if (content.log_odds != 0.0f) visit(cell, content);
    });
  }

  // Number of tiles allocated, and whether 'cell' of this grid and of 'other' are stored in the
  // very same tile (shared, not yet copied).
  std::size_t TileCount() const;
  bool SharesTileWith(const OccupancyGrid& other, const CellIndex& cell) const;

 private:
  // Index into tiles_ of the tile holding tile coordinates (tx, ty), or -1 outside.
  long TileSlot(int tx, int ty) const {
    const int col = tx - tile_min_x_;
    const int row = ty - tile_min_y_;
    if (col < 0 || row < 0 || col >= tiles_wide_ || row >= tiles_high_) return -1;
    return static_cast<long>(row) * tiles_wide_ + col;
  }
  static const GridCell kUnknownCell;
  // Calls visit(cell, content) for every cell of every tile allocated, tile by tile.
  template <typename Visit>
  void ForEachStoredCell(Visit&& visit) const {
    for (int row = 0; row < tiles_high_; ++row) {
      for (int col = 0; col < tiles_wide_; ++col) {
        const auto& tile = tiles_[static_cast<std::size_t>(row) * tiles_wide_ + col];
        if (!tile) continue;
        for (int j = 0; j < kTileSize; ++j) {
          for (int i = 0; i < kTileSize; ++i) {
            visit(CellIndex{(tile_min_x_ + col) * kTileSize + i, (tile_min_y_ + row) * kTileSize + j},
                  tile->cells[j * kTileSize + i]);
          }
        }
      }
    }
  }
  // Makes tile (tx, ty) exist and be owned by this grid alone; returns it.
  Tile& MutableTile(int tx, int ty);
  // Brings the hit bit of cell (ox, oy) of 'tile' up to date with the cell.
  static void SetHitBit(Tile* tile, int ox, int oy) {
    std::uint64_t& row = tile->hit_and_positive_rows[oy];
    const std::uint64_t bit = std::uint64_t{1} << ox;
    row = IsHitAndPositive(tile->cells[oy * kTileSize + ox]) ? row | bit : row & ~bit;
  }
  void GrowToInclude(int tx, int ty);

  OccupancyGridOptions options_;
  double inverse_resolution_ = 20.0;
  float log_odds_min_ = -5.0f;  // the options' clamps, as the cells store them
  float log_odds_max_ = 5.0f;
  // Dense window of tile pointers covering tile coordinates [tile_min_x_, tile_min_x_ +
  // tiles_wide_) × [tile_min_y_, tile_min_y_ + tiles_high_); null = never written.
  std::vector<std::shared_ptr<Tile>> tiles_;
  int tile_min_x_ = 0;
  int tile_min_y_ = 0;
  int tiles_wide_ = 0;
  int tiles_high_ = 0;
};

}  // namespace contextslam::mapping
