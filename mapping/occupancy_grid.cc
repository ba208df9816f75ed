#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace contextslam::mapping {

const GridCell OccupancyGrid::kUnknownCell{};

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options)
    : options_(options),
      inverse_resolution_(1.0 / options.resolution_m),
      log_odds_min_(static_cast<float>(options.log_odds_min)),
      log_odds_max_(static_cast<float>(options.log_odds_max)) {
  assert(options_.resolution_m > 0.0);
}

Eigen::Vector2d OccupancyGrid::CellCenter(const CellIndex& cell) const {
  return {(cell.x + 0.5) * options_.resolution_m, (cell.y + 0.5) * options_.resolution_m};
}

double OccupancyGrid::Probability(const CellIndex& cell) const {
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(LogOdds(cell))));
}

void OccupancyGrid::GrowToInclude(int tx, int ty) {
  if (TileSlot(tx, ty) >= 0) return;
  int min_x = tile_min_x_, min_y = tile_min_y_;
  int max_x = tile_min_x_ + tiles_wide_ - 1, max_y = tile_min_y_ + tiles_high_ - 1;
  if (tiles_.empty()) {
    min_x = max_x = tx;
    min_y = max_y = ty;
  }
  // Grow by at least a quarter of the current size, so a growing map reallocates rarely.
  const int margin_x = std::max(1, tiles_wide_ / 4);
  const int margin_y = std::max(1, tiles_high_ / 4);
  if (tx < min_x) min_x = tx - margin_x;
  if (tx > max_x) max_x = tx + margin_x;
  if (ty < min_y) min_y = ty - margin_y;
  if (ty > max_y) max_y = ty + margin_y;
  const int wide = max_x - min_x + 1;
  const int high = max_y - min_y + 1;
  std::vector<std::shared_ptr<Tile>> grown(static_cast<std::size_t>(wide) * high);
  for (int row = 0; row < tiles_high_; ++row) {
    for (int col = 0; col < tiles_wide_; ++col) {
      const int new_col = tile_min_x_ + col - min_x;
      const int new_row = tile_min_y_ + row - min_y;
      grown[static_cast<std::size_t>(new_row) * wide + new_col] =
          std::move(tiles_[static_cast<std::size_t>(row) * tiles_wide_ + col]);
    }
  }
  tiles_ = std::move(grown);
  tile_min_x_ = min_x;
  tile_min_y_ = min_y;
  tiles_wide_ = wide;
  tiles_high_ = high;
}

OccupancyGrid::Tile& OccupancyGrid::MutableTile(int tx, int ty) {
  GrowToInclude(tx, ty);
  std::shared_ptr<Tile>& tile = tiles_[TileSlot(tx, ty)];
  if (!tile) {
    tile = std::make_shared<Tile>();
  } else if (tile.use_count() > 1) {
    tile = std::make_shared<Tile>(*tile);  // copy on write
  }
  return *tile;
}

void OccupancyGrid::AddLogOdds(const CellIndex& cell, float delta) {
  WriteCursor cursor;
  AddLogOdds(cell, delta, &cursor);
}

void OccupancyGrid::AddHit(const Eigen::Vector2d& hit) {
  const CellIndex index = WorldToCell(hit);
  Tile& tile = MutableTile(TileOf(index.x), TileOf(index.y));
  const int ox = OffsetInTile(index.x), oy = OffsetInTile(index.y);
  GridCell& cell = tile.cells[oy * kTileSize + ox];
  cell.log_odds = std::clamp(cell.log_odds + static_cast<float>(options_.log_odds_hit),
                             static_cast<float>(options_.log_odds_min), static_cast<float>(options_.log_odds_max));
  if (cell.hits < kMaxHitsInMean) ++cell.hits;
  const Eigen::Vector2d offset = (hit - CellCenter(index)) * (GridCell::kHitOffsetScale / options_.resolution_m);
  const float n = cell.hits;
  auto blend = [n](std::int8_t mean, double sample) {
    const double value = mean + (std::clamp(sample, -127.0, 127.0) - mean) / n;
    return static_cast<std::int8_t>(std::lround(std::clamp(value, -127.0, 127.0)));
  };
  cell.hit_dx = blend(cell.hit_dx, offset.x());
  cell.hit_dy = blend(cell.hit_dy, offset.y());
  SetHitBit(&tile, ox, oy);
}

void OccupancyGrid::SetCell(const CellIndex& cell, const GridCell& content) {
  Tile& tile = MutableTile(TileOf(cell.x), TileOf(cell.y));
  const int ox = OffsetInTile(cell.x), oy = OffsetInTile(cell.y);
  tile.cells[oy * kTileSize + ox] = content;
  SetHitBit(&tile, ox, oy);
}

CellBox OccupancyGrid::KnownBounds() const {
  CellBox box;
  ForEachStoredCell([&](const CellIndex& cell, const GridCell& content) {
    if (content.log_odds == 0.0f) return;
    if (box.empty) {
      box.min = box.max = cell;
      box.empty = false;
      return;
    }
    box.min.x = std::min(box.min.x, cell.x);
    box.min.y = std::min(box.min.y, cell.y);
    box.max.x = std::max(box.max.x, cell.x);
    box.max.y = std::max(box.max.y, cell.y);
  });
  return box;
}

std::size_t OccupancyGrid::TileCount() const {
  return static_cast<std::size_t>(
      std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr; }));
}

bool OccupancyGrid::SharesTileWith(const OccupancyGrid& other, const CellIndex& cell) const {
  const long mine = TileSlot(TileOf(cell.x), TileOf(cell.y));
  const long theirs = other.TileSlot(TileOf(cell.x), TileOf(cell.y));
  if (mine < 0 || theirs < 0) return false;
  return tiles_[mine] != nullptr && tiles_[mine] == other.tiles_[theirs];
}

std::string OccupancyGridOptions::Validate() const {
  if (!(resolution_m > 0.0)) return "resolution_m must be positive";
  if (!(log_odds_hit > 0.0)) return "log_odds_hit must be positive";
  if (!(log_odds_miss < 0.0)) return "log_odds_miss must be negative";
  if (!(log_odds_min < 0.0)) return "log_odds_min must be negative";
  if (!(log_odds_max > 0.0)) return "log_odds_max must be positive";
  return "";
}

}  // namespace contextslam::mapping
