#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/lidar_simulator.h"
#include "eval/wall_bitmap.h"

namespace contextslam::eval {

// Whether the disc of 'radius_m' around 'center_m' (world frame) overlaps a wall cell of
// 'walls' (cells outside the bitmap are free).
bool DiscTouchesWalls(const WallBitmap& walls, const Eigen::Vector2d& center_m, double radius_m);

// The gap between the disc of 'radius_m' around 'center_m' and the nearest of 'circles' (their
// surfaces' distance; negative when they overlap), or +infinity with no circles.
double DiscClearance(const std::vector<Circle>& circles, const Eigen::Vector2d& center_m, double radius_m);

}  // namespace contextslam::eval
