#pragma once

#include <Eigen/Core>

#include "eval/wall_bitmap.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// How close to a wall a target may be and still be seen: text on a wall, or a product on a
// shelf face, sits on (or just inside) the wall's first cells, so a line of sight counts as
// clear when its first wall is no nearer than this before the target. Walls thicker than this
// hide everything behind them.
constexpr double kOcclusionToleranceM = 0.1;

// Whether world point 'target_m' is within 'max_range_m' of the sensor at 'sensor_pose' (world
// frame) and within 'max_bearing_rad' either side of its heading.
bool InFieldOfView(const frontend::Pose2& sensor_pose, const Eigen::Vector2d& target_m, double max_range_m,
                   double max_bearing_rad);

// Whether the straight line from 'from_m' to 'target_m' reaches the target before any wall
// (within kOcclusionToleranceM of it).
bool HasLineOfSight(const WallBitmap& walls, const Eigen::Vector2d& from_m, const Eigen::Vector2d& target_m);

}  // namespace contextslam::eval
