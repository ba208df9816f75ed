#pragma once

#include <cstddef>
#include <vector>

#include "frontend/pose2.h"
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

// The same repair one frame at a time, for frames that arrive as they are recorded: Apply each
// frame in order and it gets the odometry MirrorUnsignedReversing would have given it.
class UnsignedReversingMirror {
 public:
  void Apply(SensorFrame* frame);
  std::size_t mirrored() const { return mirrored_; }

 private:
  bool started_ = false;
  Pose2 previous_raw_;       // the previous frame's odometry as recorded
  Pose2 previous_repaired_;  // and as repaired
  std::size_t mirrored_ = 0;
};

}  // namespace contextslam::frontend
