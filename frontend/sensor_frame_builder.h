#pragma once

#include <vector>

#include "frontend/carmen_log.h"
#include "frontend/sensor_frame.h"

namespace contextslam::frontend {

// Makes sensor frames from log messages fed in time order, one message at a time, as
// BuildSensorFrames does for a whole log: a frame per laser message, with the scan, the robot's
// odometry pose at the scan's time (the laser message's robot pose), the velocities of the last
// ODOM before it, and the context observations that arrived since the previous frame. A
// simulator that produces messages as it runs makes its frames with this too.
class SensorFrameBuilder {
 public:
  void AddContext(const CarmenContext& context);
  void AddOdometry(const CarmenOdometry& odometry);
  // The frame of 'laser' holding 'scan' (its scan, copied or moved out by the caller); the
  // pending context goes into it.
  SensorFrame MakeFrame(const CarmenLaser& laser, LaserScan scan);

 private:
  std::vector<ContextObservation> pending_context_;
  bool has_odometry_ = false;
  double last_tv_mps_ = 0.0;
  double last_rv_radps_ = 0.0;
};

}  // namespace contextslam::frontend
