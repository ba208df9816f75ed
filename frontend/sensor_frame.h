#pragma once

#include <vector>

#include "frontend/context_observation.h"
#include "frontend/laser_scan.h"
#include "frontend/odometry.h"

namespace contextslam::frontend {

// What reaches the mapper at one time step: a laser scan, the odometry pose of the robot at the
// scan's time, and every context observation that arrived since the previous frame.
struct SensorFrame {
  double timestamp_s = 0.0;
  LaserScan scan;
  Odometry odometry;
  std::vector<ContextObservation> context;
};

}  // namespace contextslam::frontend
