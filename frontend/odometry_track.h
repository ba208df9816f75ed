#pragma once

#include <vector>

#include "frontend/odometry.h"

namespace contextslam::frontend {

// The odometry readings of a recording in time order, asked for the robot's pose at any time,
// as a tf buffer answers: the linear interpolation of the two readings around it.
//
// Where a log holds stretches recorded twice over with overlapping stamps (Intel's ODOM stream
// steps back in time 602 times), the two readings around a time may come from different
// stretches; a CARMEN line that carries its own odometry pose avoids that, a bag cannot.
class OdometryTrack {
 public:
  // 'readings' in any order (ties keep it); not empty.
  explicit OdometryTrack(std::vector<Odometry> readings);

  // The odometry at 'time_s': exactly a reading when one has that stamp (the first of them),
  // held before the first and after the last reading, else interpolated, the heading along the
  // shorter arc; velocities are the earlier reading's.
  Odometry At(double time_s) const;

 private:
  std::vector<Odometry> readings_;
};

}  // namespace contextslam::frontend
