#pragma once

#include <cstddef>
#include <vector>

#include "frontend/pose2.h"

namespace contextslam::frontend {

// One planar laser scan in the laser's own frame (x forward, y left).
// Beam i points at angle_min_rad + i * angle_increment_rad and measured ranges[i] metres.
// A range at or beyond range_max_m is a no-return (nothing hit within range): it says the
// beam's path is free but marks no obstacle. A range below range_min_m carries no information.
struct LaserScan {
  double timestamp_s = 0.0;
  std::vector<float> ranges_m;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  // Pose of the laser in the robot frame (the mounting offset).
  Pose2 laser_offset;
  // Per-beam weight that the beam sees static structure (1 = static, 0 = dynamic obstacle).
  // Empty means every beam has weight 1.
  std::vector<float> static_weights;

  std::size_t size() const { return ranges_m.size(); }
  double BeamAngle(std::size_t i) const { return angle_min_rad + static_cast<double>(i) * angle_increment_rad; }
  bool IsNoReturn(std::size_t i) const { return ranges_m[i] >= range_max_m; }
  bool IsValid(std::size_t i) const { return ranges_m[i] >= range_min_m; }
  float StaticWeight(std::size_t i) const { return static_weights.empty() ? 1.0f : static_weights[i]; }
};

}  // namespace contextslam::frontend
