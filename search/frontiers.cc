#include "search/frontiers.h"

#include <algorithm>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace contextslam::search {
namespace {

constexpr int kRowStep4[] = {-1, 1, 0, 0};
constexpr int kColStep4[] = {0, 0, -1, 1};

bool HasFreeNeighbour4(const GridRaster& raster, int row, int col) {
  for (int k = 0; k < 4; ++k) {
    if (raster.At(row + kRowStep4[k], col + kColStep4[k]) == kFree) return true;
  }
  return false;
}

// The free 4-neighbours of the cluster's cells, as pixel (row, col) pairs.
std::vector<cv::Point> FreeCellsNextTo(const GridRaster& raster, const std::vector<cv::Point>& cluster) {
  std::vector<cv::Point> free_cells;
  for (const cv::Point& cell : cluster) {
    for (int k = 0; k < 4; ++k) {
      const int row = cell.y + kRowStep4[k], col = cell.x + kColStep4[k];
      if (raster.At(row, col) == kFree) free_cells.emplace_back(col, row);
    }
  }
  return free_cells;
}

// Whether an occupied cell lies within 'reach' cells (a square) of (row, col).
bool NearOccupied(const GridRaster& raster, int row, int col, int reach) {
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (raster.At(row + dr, col + dc) == kOccupied) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<Frontier> FindFrontiers(const GridRaster& raster, const FrontierOptions& options) {
  cv::Mat1b frontier_mask(raster.rows(), raster.cols(), static_cast<std::uint8_t>(0));
  for (int row = 0; row < raster.rows(); ++row) {
    for (int col = 0; col < raster.cols(); ++col) {
      if (raster.At(row, col) == kUnknown && HasFreeNeighbour4(raster, row, col) &&
          !(options.wall_reach_cells > 0 && NearOccupied(raster, row, col, options.wall_reach_cells))) {
        frontier_mask(row, col) = 1;
      }
    }
  }
  cv::Mat1i labels;
  const int label_count = cv::connectedComponents(frontier_mask, labels, 8, CV_32S);
  std::vector<std::vector<cv::Point>> clusters(label_count);
  for (int row = 0; row < raster.rows(); ++row) {
    for (int col = 0; col < raster.cols(); ++col) {
      if (labels(row, col) > 0) clusters[labels(row, col)].emplace_back(col, row);
    }
  }

  std::vector<Frontier> frontiers;
  for (int label = 1; label < label_count; ++label) {
    const std::vector<cv::Point>& cluster = clusters[label];
    if (static_cast<int>(cluster.size()) < options.min_size_cells) continue;
    Frontier frontier;
    for (const cv::Point& cell : cluster) {
      frontier.cells_m.push_back(raster.Center(cell.y, cell.x));
      frontier.centroid_m += frontier.cells_m.back();
    }
    frontier.centroid_m /= static_cast<double>(cluster.size());
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Point& cell : FreeCellsNextTo(raster, cluster)) {
      const Eigen::Vector2d center = raster.Center(cell.y, cell.x);
      const double distance = (center - frontier.centroid_m).squaredNorm();
      if (distance < best) best = distance, frontier.goal_m = center;
    }
    frontiers.push_back(std::move(frontier));
  }
  return frontiers;
}

void FrontierBlacklist::ReportFailure(const Eigen::Vector2d& goal_m, double time_s) {
  failures_.push_back({goal_m, time_s});
}

// Replays the failures near 'goal_m' in time order: every 'failures_to_blacklist' of them start
// a ban of 'duration_s'; failures before a ban count towards that ban only.
bool FrontierBlacklist::IsBlacklisted(const Eigen::Vector2d& goal_m, double time_s) const {
  std::vector<double> times;
  for (const Failure& failure : failures_) {
    if (failure.time_s <= time_s && (failure.goal_m - goal_m).norm() <= options_.radius_m) {
      times.push_back(failure.time_s);
    }
  }
  std::sort(times.begin(), times.end());
  int count = 0;
  double banned_until = -std::numeric_limits<double>::infinity();
  for (const double t : times) {
    if (t <= banned_until) continue;  // a failure during a ban does not extend it
    if (++count >= options_.failures_to_blacklist) banned_until = t + options_.duration_s, count = 0;
  }
  return time_s <= banned_until;
}

}  // namespace contextslam::search
