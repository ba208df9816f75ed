#include "search/scan_corridor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace contextslam::search {

double FreeCorridorLength(const frontend::LaserScan& scan, double direction_rad, double half_width_m) {
  const Eigen::Vector2d along(std::cos(direction_rad), std::sin(direction_rad));
  double free = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i) || scan.IsNoReturn(i) || !std::isfinite(scan.ranges_m[i])) continue;
    const double angle = scan.BeamAngle(i), range = scan.ranges_m[i];
    const Eigen::Vector2d hit =
        scan.laser_offset.TransformPoint(Eigen::Vector2d(range * std::cos(angle), range * std::sin(angle)));
    const double ahead = hit.dot(along), aside = std::abs(hit.x() * along.y() - hit.y() * along.x());
    if (ahead > 0.0 && aside <= half_width_m) free = std::min(free, ahead);
  }
  return free;
}

}  // namespace contextslam::search
