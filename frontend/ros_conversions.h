#pragma once

#include <cstdint>

namespace contextslam::frontend {

// Conversions between contextslam's numbers and the fields of ROS messages, chosen so that a
// value written to a bag reads back as the same double wherever the message can hold it. They
// need no ROS header: the bag reader and writer share them, and tests check them alone.

// A ROS time: whole seconds and nanoseconds.
struct RosStamp {
  std::uint32_t sec = 0;
  std::uint32_t nsec = 0;
};

// 'seconds' (0 <= seconds < 2^32) rounded to the nearest nanosecond.
RosStamp StampFromSeconds(double seconds);

// The double nearest to sec + nsec·1e-9 (correctly rounded, unlike ros::Time::toSec, so that
// 976052857.337284000 gives the same double as the text "976052857.337284" in a CARMEN log).
double SecondsFromStamp(std::uint32_t sec, std::uint32_t nsec);

// The double of the shortest decimal that reads back to 'value'. ROS stores a scan's angles and
// limits as float32; they were nearly always written from a short decimal (a configuration value
// such as -2.356 or 80.0), and this gives back that decimal's double, not -2.3559999465942383.
double DoubleFromFloatDecimal(float value);

// The heading of a rotation given as a quaternion, about z, in (-pi, pi].
double YawFromQuaternion(double x, double y, double z, double w);

// A rotation by 'yaw_rad' about z as the quaternion (0, 0, z, w), picked among the quaternions
// within a few units in the last place of (sin(yaw/2), cos(yaw/2)) so that YawFromQuaternion
// gives 'yaw_rad' back exactly.
struct PlanarQuaternion {
  double z = 0.0;
  double w = 1.0;
};
PlanarQuaternion QuaternionFromYaw(double yaw_rad);

}  // namespace contextslam::frontend
