#pragma once

#include <vector>

#include "frontend/carmen_log.h"
#include "frontend/sensor_frame.h"

namespace contextslam::frontend {

// Turns a time-ordered log into what the mapper consumes: one frame per laser message, holding
// the scan, the robot's odometry pose at the scan's time, and the context observations that
// arrived since the previous frame (observations after the last scan have no frame).
std::vector<SensorFrame> BuildSensorFrames(const CarmenLog& log);
// The same, moving the scans out of 'log' instead of copying them (its laser messages are left
// without ranges).
std::vector<SensorFrame> BuildSensorFrames(CarmenLog&& log);

// The TRUEPOS messages of 'log', in log order.
std::vector<CarmenTruePose> TruePoses(const CarmenLog& log);

}  // namespace contextslam::frontend
