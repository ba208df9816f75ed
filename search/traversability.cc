#include "search/traversability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace contextslam::search {
namespace {

// 255 where the robot's centre could be, 0 on blocking cells (distanceTransform measures the
// distance to the nearest zero pixel).
cv::Mat1b NonBlockingMask(const GridRaster& raster, bool unknown_is_free) {
  cv::Mat1b mask(raster.state.size(), static_cast<std::uint8_t>(255));
  for (int row = 0; row < raster.rows(); ++row) {
    const std::uint8_t* state = raster.state.ptr<std::uint8_t>(row);
    std::uint8_t* out = mask.ptr<std::uint8_t>(row);
    for (int col = 0; col < raster.cols(); ++col) {
      const bool blocking = state[col] == kOccupied || (state[col] == kUnknown && !unknown_is_free);
      if (blocking) out[col] = 0;
    }
  }
  return mask;
}

}  // namespace

TraversabilityMap::TraversabilityMap(GridRaster raster, const TraversabilityOptions& options)
    : raster_(std::move(raster)), options_(options) {
  clearance_m_ = cv::Mat1f(raster_.state.size(), 0.0f);
  if (raster_.state.empty()) return;
  // Beyond the raster nothing is known: a one-pixel blocking frame keeps the robot away from
  // the edge unless unknown space counts as free.
  const int frame = options_.unknown_is_free ? 0 : 1;
  cv::Mat1b mask;
  cv::copyMakeBorder(NonBlockingMask(raster_, options_.unknown_is_free), mask, frame, frame, frame, frame,
                     cv::BORDER_CONSTANT, cv::Scalar(0));
  if (cv::countNonZero(mask) == mask.rows * mask.cols) {  // nothing blocks anywhere
    clearance_m_.setTo(std::numeric_limits<float>::infinity());
    return;
  }
  cv::Mat1f distance_px;
  cv::distanceTransform(mask, distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat1f inner = distance_px(cv::Rect(frame, frame, raster_.cols(), raster_.rows()));
  // Centre-to-centre distance less half a cell: the blocking cell fills its whole square.
  const float resolution = static_cast<float>(raster_.resolution_m);
  for (int row = 0; row < raster_.rows(); ++row) {
    for (int col = 0; col < raster_.cols(); ++col) {
      const float d = inner(row, col);
      clearance_m_(row, col) = d <= 0.0f ? 0.0f : std::max(0.0f, (d - 0.5f) * resolution);
    }
  }
}

double TraversabilityMap::ClearanceM(const Eigen::Vector2d& p) const {
  int row = 0, col = 0;
  raster_.ToPixel(p, &row, &col);
  if (!raster_.Contains(row, col)) return 0.0;
  return clearance_m_(row, col);
}

bool TraversabilityMap::IsTraversable(const Eigen::Vector2d& p) const {
  return ClearanceM(p) >= required_clearance_m();
}

bool TraversabilityMap::SegmentTraversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Every pixel the segment touches, in order (Amanatides and Woo, "A Fast Voxel Traversal
  // Algorithm", Eurographics 1987), so no pixel corner slips between two samples. Through a
  // pixel corner exactly, both pixels beside the corner are checked too.
  const double resolution = raster_.resolution_m;
  const Eigen::Vector2d from(a.x() / resolution - raster_.origin.x, a.y() / resolution - raster_.origin.y);
  const Eigen::Vector2d delta = (b - a) / resolution;  // in pixels
  int row = 0, col = 0, end_row = 0, end_col = 0;
  raster_.ToPixel(a, &row, &col);
  raster_.ToPixel(b, &end_row, &end_col);
  const auto clear = [this](int r, int c) {
    return raster_.Contains(r, c) && clearance_m_(r, c) >= required_clearance_m();
  };
  if (!clear(row, col)) return false;
  const int step_col = delta.x() > 0.0 ? 1 : -1, step_row = delta.y() > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double t_delta_col = delta.x() != 0.0 ? 1.0 / std::abs(delta.x()) : kNever;
  const double t_delta_row = delta.y() != 0.0 ? 1.0 / std::abs(delta.y()) : kNever;
  double t_col = delta.x() != 0.0 ? ((col + (step_col > 0 ? 1 : 0)) - from.x()) / delta.x() : kNever;
  double t_row = delta.y() != 0.0 ? ((row + (step_row > 0 ? 1 : 0)) - from.y()) / delta.y() : kNever;
  const int crossings = std::abs(end_row - row) + std::abs(end_col - col);
  for (int i = 0; i < crossings && (row != end_row || col != end_col); ++i) {
    if (t_col < t_row) {
      col += step_col;
      t_col += t_delta_col;
    } else if (t_row < t_col) {
      row += step_row;
      t_row += t_delta_row;
    } else {
      if (!clear(row, col + step_col) || !clear(row + step_row, col)) return false;
      col += step_col;
      row += step_row;
      t_col += t_delta_col;
      t_row += t_delta_row;
      ++i;
    }
    if (!clear(row, col)) return false;
  }
  return clear(end_row, end_col);
}

bool TraversabilityMap::NearestTraversable(const Eigen::Vector2d& p, double radius_m, Eigen::Vector2d* out) const {
  if (IsTraversable(p)) {
    *out = p;
    return true;
  }
  int center_row = 0, center_col = 0;
  raster_.ToPixel(p, &center_row, &center_col);
  const int reach = static_cast<int>(std::ceil(radius_m / raster_.resolution_m));
  const double required = required_clearance_m();
  double best_distance = std::numeric_limits<double>::infinity();
  // Scanned in pixel order with a strict comparison: ties always go to the same cell.
  for (int row = std::max(0, center_row - reach); row <= std::min(raster_.rows() - 1, center_row + reach); ++row) {
    for (int col = std::max(0, center_col - reach); col <= std::min(raster_.cols() - 1, center_col + reach); ++col) {
      if (clearance_m_(row, col) < required) continue;
      const Eigen::Vector2d center = raster_.Center(row, col);
      const double distance = (center - p).norm();
      if (distance <= radius_m && distance < best_distance) {
        best_distance = distance;
        *out = center;
      }
    }
  }
  return std::isfinite(best_distance);
}

}  // namespace contextslam::search
