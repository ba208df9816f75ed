#include "pipeline/run_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace contextslam::pipeline {

std::string RunLimits::Validate() const {
  if (!(max_map_cells >= 1.0)) return "max_map_cells must be at least 1";
  if (max_particles < 1) return "max_particles must be at least 1";
  if (max_threads < 1) return "max_threads must be at least 1";
  return "";
}

double OdometryMapCells(const std::vector<frontend::SensorFrame>& frames, double resolution_m, double margin_m) {
  if (frames.empty()) return 0.0;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const frontend::SensorFrame& frame : frames) {
    const frontend::Pose2& pose = frame.odometry.pose;
    min_x = std::min(min_x, pose.x_m);
    max_x = std::max(max_x, pose.x_m);
    min_y = std::min(min_y, pose.y_m);
    max_y = std::max(max_y, pose.y_m);
  }
  const double wide = std::ceil((max_x - min_x + 2.0 * margin_m) / resolution_m);
  const double high = std::ceil((max_y - min_y + 2.0 * margin_m) / resolution_m);
  return std::max(1.0, wide) * std::max(1.0, high);
}

std::optional<frontend::InputError> CheckMapSize(const std::string& log,
                                                 const std::vector<frontend::SensorFrame>& frames, double resolution_m,
                                                 double margin_m, const RunLimits& limits) {
  const double cells = OdometryMapCells(frames, resolution_m, margin_m);
  if (cells <= limits.max_map_cells) return std::nullopt;
  char reason[256];
  std::snprintf(reason, sizeof reason,
                "the odometry spans a map of at least %.3g cells at %g m resolution, beyond limits.max_map_cells "
                "(%.3g): a coarser --resolution or a higher limit maps it",
                cells, resolution_m, limits.max_map_cells);
  return frontend::InputError{log, 0, reason};
}

}  // namespace contextslam::pipeline
