#include "search/travel_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace contextslam::search {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kNeighbourRows[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
constexpr int kNeighbourCols[8] = {-1, 0, 1, -1, 1, -1, 0, 1};

// A start that is not traversable itself (the robot brushed a wall in the map) is moved to the
// nearest traversable cell within this distance.
constexpr double kStartSnapRadiusM = 0.5;

}  // namespace

TravelDistanceField::TravelDistanceField(const TraversabilityMap& map, const Eigen::Vector2d& start_m) : map_(&map) {
  const GridRaster& raster = map.raster();
  distance_m_ = cv::Mat1f(raster.state.size(), kInfinity);
  Eigen::Vector2d start;
  if (!map.NearestTraversable(start_m, kStartSnapRadiusM, &start)) return;
  int start_row = 0, start_col = 0;
  raster.ToPixel(start, &start_row, &start_col);

  // Traversability of each pixel, looked up once.
  cv::Mat1b traversable(raster.state.size(), static_cast<std::uint8_t>(0));
  for (int row = 0; row < raster.rows(); ++row) {
    for (int col = 0; col < raster.cols(); ++col) {
      traversable(row, col) = map.IsTraversable(raster.Center(row, col)) ? 1 : 0;
    }
  }

  // Dijkstra; equal distances pop in pixel order, so the field never depends on the heap.
  using Entry = std::pair<float, int>;  // distance, row * cols + col
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const float step_m = static_cast<float>(raster.resolution_m);
  const float diagonal_step_m = step_m * static_cast<float>(std::sqrt(2.0));
  distance_m_(start_row, start_col) = 0.0f;
  open.push({0.0f, start_row * raster.cols() + start_col});
  while (!open.empty()) {
    const auto [distance, index] = open.top();
    open.pop();
    const int row = index / raster.cols(), col = index % raster.cols();
    if (distance > distance_m_(row, col)) continue;  // a stale entry
    for (int k = 0; k < 8; ++k) {
      const int next_row = row + kNeighbourRows[k], next_col = col + kNeighbourCols[k];
      if (!raster.Contains(next_row, next_col) || !traversable(next_row, next_col)) continue;
      const bool diagonal = kNeighbourRows[k] != 0 && kNeighbourCols[k] != 0;
      const float next = distance + (diagonal ? diagonal_step_m : step_m);
      if (next < distance_m_(next_row, next_col)) {
        distance_m_(next_row, next_col) = next;
        open.push({next, next_row * raster.cols() + next_col});
      }
    }
  }
}

double TravelDistanceField::DistanceM(const Eigen::Vector2d& p) const {
  int row = 0, col = 0;
  map_->raster().ToPixel(p, &row, &col);
  if (!map_->raster().Contains(row, col)) return std::numeric_limits<double>::infinity();
  return distance_m_(row, col);
}

std::vector<Eigen::Vector2d> TravelDistanceField::PathTo(const Eigen::Vector2d& p) const {
  const GridRaster& raster = map_->raster();
  int row = 0, col = 0;
  raster.ToPixel(p, &row, &col);
  if (!raster.Contains(row, col) || !std::isfinite(distance_m_(row, col))) return {};
  std::vector<Eigen::Vector2d> path{raster.Center(row, col)};
  // Every reached pixel but the start has a neighbour nearer the start: step to the nearest.
  while (distance_m_(row, col) > 0.0f) {
    int best_row = row, best_col = col;
    for (int k = 0; k < 8; ++k) {
      const int next_row = row + kNeighbourRows[k], next_col = col + kNeighbourCols[k];
      if (raster.Contains(next_row, next_col) && distance_m_(next_row, next_col) < distance_m_(best_row, best_col)) {
        best_row = next_row;
        best_col = next_col;
      }
    }
    if (best_row == row && best_col == col) break;  // only the start has no nearer neighbour
    row = best_row;
    col = best_col;
    path.push_back(raster.Center(row, col));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace contextslam::search
