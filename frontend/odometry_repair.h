#pragma once

#include <cstddef>
#include <vector>

#include "frontend/sensor_frame.h"

namespace contextslam::frontend {

// Some logs integrate their odometry poses from the speed without its sign: while the robot
// backs up, the ODOM velocity is negative but the pose moves forward along the heading (all 315
// such increments of FR079). A scan matcher started from these poses is 2·v·Δt off per scan
// (0.2 m at FR079's 5 Hz) and loses track. Between consecutive frames whose later one reports a
// negative velocity, an increment that moves forward is mirrored (x and y negated, the turn
// kept) and the poses after it are re-chained from the increments. Frames before the first
// mirrored increment keep their poses bit for bit. Returns the number of increments mirrored.
std::size_t MirrorUnsignedReversing(std::vector<SensorFrame>* frames);

}  // namespace contextslam::frontend
