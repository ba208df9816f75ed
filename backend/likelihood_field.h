#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "mapping/occupancy_grid.h"

namespace contextslam::backend {

// Per cell of 'box' (row-major, box.Width() per row): the distance in cells from the cell to the
// nearest cell of 'grid' above 'occupied_log_odds' (OpenCV's exact Euclidean distance transform).
std::vector<float> CellDistancesToObstacles(const mapping::OccupancyGrid& grid, const mapping::CellBox& box,
                                            double occupied_log_odds);

// A precomputed scan-matching score over a grid's known area (Olson, "Real-time correlative scan
// matching", ICRA 2009): per cell exp(-d² / (2σ²)), d the distance from the cell to the nearest
// occupied cell, so scoring a candidate pose costs one lookup per beam.
class LikelihoodField {
 public:
  LikelihoodField() = default;  // empty: every lookup is unknown
  // From 'grid': cells above 'occupied_log_odds' are obstacles; 'sigma_m' sets the kernel.
  LikelihoodField(const mapping::OccupancyGrid& grid, double occupied_log_odds, double sigma_m);
  // The same from the distances CellDistancesToObstacles gave over the grid's known bounds 'box'.
  LikelihoodField(const mapping::OccupancyGrid& grid, const mapping::CellBox& box,
                  const std::vector<float>& distance_cells, double sigma_m);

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
    const int x = static_cast<int>(std::floor(p.x() * inverse_resolution_)) - min_x_;
    const int y = static_cast<int>(std::floor(p.y() * inverse_resolution_)) - min_y_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1.0f;
    return values_[static_cast<std::size_t>(y) * width_ + x];
  }

  bool empty() const { return values_.empty(); }
  double resolution() const { return 1.0 / inverse_resolution_; }

  // The same lookup in two steps, for searches that shift many points by whole cells: the cell
  // (field coordinates) holding 'p', and the value of a cell, negative outside or unknown.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() * inverse_resolution_)) - min_x_,
            static_cast<int>(std::floor(p.y() * inverse_resolution_)) - min_y_};
  }
  float ValueOfCell(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1.0f;
    return values_[static_cast<std::size_t>(y) * width_ + x];
  }
  // The cells of field row 'y' (0 ≤ y < height()), width() of them: for searches that read a
  // block known to lie inside the field without a bounds check per cell.
  const float* Row(int y) const { return values_.data() + static_cast<std::size_t>(y) * width_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // Each cell the largest value at it and 'offsets' cells up (increasing, the first 0).
  LikelihoodField PooledOver(const std::vector<int>& offsets) const;

  double inverse_resolution_ = 20.0;
  int min_x_ = 0;
  int min_y_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> values_;  // row-major, -1 for unknown cells
};

}  // namespace contextslam::backend
