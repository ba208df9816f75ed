#pragma once

namespace contextslam::frontend {

// The connection header field in which a bag written by contextslam keeps a ROBOTLASER1's or
// RAWLASER's constants that a LaserScan has no field for: "laser_type accuracy remission_mode
// forward_safety_dist side_safety_dist turn_axis". Other ROS tools ignore it.
inline constexpr char kCarmenLaserField[] = "carmen_laser";

}  // namespace contextslam::frontend
