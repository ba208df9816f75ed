#include "eval/visibility.h"

#include <cmath>

#include "eval/lidar_simulator.h"

namespace contextslam::eval {

bool InFieldOfView(const frontend::Pose2& sensor_pose, const Eigen::Vector2d& target_m, double max_range_m,
                   double max_bearing_rad) {
  const Eigen::Vector2d rel = target_m - sensor_pose.Translation();
  if (rel.norm() > max_range_m) return false;
  const double bearing = frontend::NormalizeAngle(std::atan2(rel.y(), rel.x()) - sensor_pose.theta_rad);
  return std::abs(bearing) <= max_bearing_rad;
}

bool HasLineOfSight(const WallBitmap& walls, const Eigen::Vector2d& from_m, const Eigen::Vector2d& target_m) {
  const Eigen::Vector2d rel = target_m - from_m;
  const double distance = rel.norm();
  const double limit = distance - kOcclusionToleranceM;
  if (limit <= 0.0) return true;
  const double hit = CastRayOnWalls(walls, from_m, std::atan2(rel.y(), rel.x()), limit);
  return hit == kNoHit || hit >= limit;
}

}  // namespace contextslam::eval
