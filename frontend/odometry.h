#pragma once

#include "frontend/pose2.h"

namespace contextslam::frontend {

// A wheel-odometry reading: the robot pose in the odometry frame, which drifts, and its
// translational (m/s) and rotational (rad/s) velocity.
struct Odometry {
  double timestamp_s = 0.0;
  Pose2 pose;
  double tv_mps = 0.0;
  double rv_radps = 0.0;
};

}  // namespace contextslam::frontend
