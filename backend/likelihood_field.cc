#include "backend/likelihood_field.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace contextslam::backend {
namespace {

// A stored tile that is all 0 (known free space far from any wall, most of a large room) is one
// tile shared by every field.
template <typename Tile>
const std::shared_ptr<const Tile>& ZeroTile() {
  static const std::shared_ptr<const Tile> zero = [] {
    auto tile = std::make_shared<Tile>();
    tile->fill(0.0f);
    return std::shared_ptr<const Tile>(std::move(tile));
  }();
  return zero;
}

// How a tile of values is kept: not at all when every cell is −1 (unknown), as the shared zero
// tile when every cell is 0.
template <typename Tile>
std::shared_ptr<const Tile> Stored(const Tile& values) {
  if (std::all_of(values.begin(), values.end(), [](float v) { return v == -1.0f; })) return nullptr;
  if (std::all_of(values.begin(), values.end(), [](float v) { return v == 0.0f; })) return ZeroTile<Tile>();
  return std::make_shared<const Tile>(values);
}

}  // namespace

const std::array<float, LikelihoodField::kTile> LikelihoodField::kUnknownRow = [] {
  std::array<float, kTile> row;
  row.fill(-1.0f);
  return row;
}();

void LikelihoodField::Reset(int min_x, int min_y, int width, int height) {
  min_x_ = min_x;
  min_y_ = min_y;
  width_ = width;
  height_ = height;
  offset_x_ = mapping::OccupancyGrid::OffsetInTile(min_x);
  offset_y_ = mapping::OccupancyGrid::OffsetInTile(min_y);
  tiles_wide_ = (offset_x_ + width + kTile - 1) >> kTileLog2;
  tiles_high_ = (offset_y_ + height + kTile - 1) >> kTileLog2;
  tiles_.assign(static_cast<std::size_t>(tiles_wide_) * tiles_high_, nullptr);
}

LikelihoodField::LikelihoodField(const mapping::OccupancyGrid& grid, double occupied_log_odds, double sigma_m,
                                 Unknown unknown)
    : inverse_resolution_(1.0 / grid.resolution()) {
  const mapping::CellBox box = grid.KnownBounds();
  if (box.empty) return;
  Reset(box.min.x, box.min.y, box.Width(), box.Height());
  const bool keep_value = unknown == Unknown::kUnknownKeepsValue;
  const double resolution = grid.resolution();
  const double inverse_two_sigma2 = 1.0 / (2.0 * sigma_m * sigma_m);
  // Beyond 14.5 σ the kernel is below the smallest float: the distance to the nearest obstacle
  // only matters up to there, so each tile's distances come from the tile and a border that
  // wide, and are exact wherever they matter.
  const int reach = std::clamp(static_cast<int>(std::ceil(14.5 * sigma_m / resolution)), 1, kTile);
  const int window = kTile + 2 * reach;
  cv::Mat free(window, window, CV_8UC1);
  cv::Mat distance;
  const int first_tx = mapping::OccupancyGrid::TileOf(min_x_);
  const int first_ty = mapping::OccupancyGrid::TileOf(min_y_);
  Tile values;
  for (int row = 0; row < tiles_high_; ++row) {
    for (int col = 0; col < tiles_wide_; ++col) {
      const int tx = first_tx + col, ty = first_ty + row;
      const mapping::OccupancyGrid::Tile* cells = grid.FindTile(tx, ty);
      if (cells == nullptr && !keep_value) continue;  // every cell unknown: −1
      bool near_tiles = cells != nullptr;
      for (int dy = -1; dy <= 1 && !near_tiles; ++dy) {
        for (int dx = -1; dx <= 1 && !near_tiles; ++dx) near_tiles = grid.FindTile(tx + dx, ty + dy) != nullptr;
      }
      if (!near_tiles) continue;  // no obstacle within reach, no known cell: −1 (and value 0)
      const int x0 = tx * kTile - reach, y0 = ty * kTile - reach;  // grid cell of window pixel (0, 0)
      bool any_obstacle = false;
      for (int j = 0; j < window; ++j) {
        auto* pixel = free.ptr<std::uint8_t>(j);
        for (int i = 0; i < window; ++i) {
          const bool obstacle = grid.LogOdds({x0 + i, y0 + j}) > occupied_log_odds;
          pixel[i] = obstacle ? 0 : 255;
          any_obstacle = any_obstacle || obstacle;
        }
      }
      if (cells == nullptr && !any_obstacle) continue;
      // distanceTransform measures the distance to the nearest zero pixel: obstacles are 0.
      if (any_obstacle) cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      for (int j = 0; j < kTile; ++j) {
        for (int i = 0; i < kTile; ++i) {
          double value = 0.0;
          if (any_obstacle) {
            const double d = distance.at<float>(j + reach, i + reach) * resolution;
            value = std::exp(-d * d * inverse_two_sigma2);
          }
          const bool known = cells != nullptr && cells->cells[j * kTile + i].log_odds != 0.0f;
          values[j * kTile + i] = known        ? static_cast<float>(value)
                                  : keep_value ? -1.0f - static_cast<float>(value)
                                               : -1.0f;
        }
      }
      tiles_[static_cast<std::size_t>(row) * tiles_wide_ + col] = Stored(values);
    }
  }
}

std::size_t LikelihoodField::TileCount() const {
  return static_cast<std::size_t>(std::count_if(
      tiles_.begin(), tiles_.end(), [](const auto& tile) { return tile != nullptr && tile != ZeroTile<Tile>(); }));
}

LikelihoodField LikelihoodField::MaxPooled(int cells) const {
  if (cells <= 1 || empty()) return *this;
  std::vector<int> offsets(static_cast<std::size_t>(cells));
  for (int i = 0; i < cells; ++i) offsets[static_cast<std::size_t>(i)] = i;
  return PooledOver(offsets);
}

LikelihoodField LikelihoodField::MaxPooledDoubled(int cells) const {
  if (empty()) return *this;
  return PooledOver({0, std::max(1, cells)});
}

LikelihoodField LikelihoodField::PooledOver(const std::vector<int>& offsets) const {
  // The pooled field reaches the largest offset further down in x and y: a block starting there
  // still holds cells of this field. Pooled cell (X, Y) is the block of cells X − grow + i,
  // Y − grow + j of this field, for i, j in 'offsets'.
  const int grow = offsets.back();
  LikelihoodField pooled;
  pooled.inverse_resolution_ = inverse_resolution_;
  pooled.Reset(min_x_ - grow, min_y_ - grow, width_ + grow, height_ + grow);
  // Whether any stored tile of this field holds a cell of x0 … x1, y0 … y1 (field coordinates).
  auto any_stored = [&](int x0, int x1, int y0, int y1) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_ - 1), y1 = std::min(y1, height_ - 1);
    if (x0 > x1 || y0 > y1) return false;
    for (int r = StoredRow(y0) >> kTileLog2; r <= StoredRow(y1) >> kTileLog2; ++r) {
      for (int c = StoredColumn(x0) >> kTileLog2; c <= StoredColumn(x1) >> kTileLog2; ++c) {
        if (tiles_[static_cast<std::size_t>(r) * tiles_wide_ + c]) return true;
      }
    }
    return false;
  };
  // Separable: the block's maximum is the column-wise maximum of the row-wise maxima. Unknown
  // cells (and those beyond the field) are negative and known ones not, so a maximum that starts
  // from −1 keeps a block with any known cell known and gives −1 to one without.
  std::vector<float> rows;
  Tile values;
  for (int row = 0; row < pooled.tiles_high_; ++row) {
    for (int col = 0; col < pooled.tiles_wide_; ++col) {
      const int x_first = col * kTile - pooled.offset_x_,
                y_first = row * kTile - pooled.offset_y_;  // pooled coordinates
      if (!any_stored(x_first - grow, x_first + kTile - 1, y_first - grow, y_first + kTile - 1)) continue;
      // Row maxima for this field's rows y_first − grow … y_first + kTile − 1.
      const int row_count = kTile + grow;
      rows.assign(static_cast<std::size_t>(row_count) * kTile, -1.0f);
      for (int r = 0; r < row_count; ++r) {
        const int y = y_first - grow + r;
        if (y < 0 || y >= height_) continue;
        for (int i = 0; i < kTile; ++i) {
          float m = -1.0f;
          for (int offset : offsets) m = std::max(m, ValueOfCell(x_first + i - grow + offset, y));
          rows[static_cast<std::size_t>(r) * kTile + i] = m;
        }
      }
      for (int j = 0; j < kTile; ++j) {
        for (int i = 0; i < kTile; ++i) {
          float m = -1.0f;
          for (int offset : offsets) m = std::max(m, rows[static_cast<std::size_t>(j + offset) * kTile + i]);
          values[j * kTile + i] = m;
        }
      }
      pooled.tiles_[static_cast<std::size_t>(row) * pooled.tiles_wide_ + col] = Stored(values);
    }
  }
  return pooled;
}

}  // namespace contextslam::backend
