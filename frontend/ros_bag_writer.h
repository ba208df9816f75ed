#pragma once

#include <string>

#include "frontend/carmen_log.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

// Writes 'log' as a ROS 1 bag (lz4-compressed chunks) that ROS tools play as a robot's
// recording and ReadRosBag reads back:
//   /odom         nav_msgs/Odometry, odom -> base_link, per ODOM (velocities in the twist)
//   /tf           tf2_msgs/TFMessage, odom -> base_link, per ODOM, and at a scan's or
//                 TRUEPOS' stamp when no ODOM there has its odometry pose
//   /tf_static    tf2_msgs/TFMessage, base_link -> each laser frame, once
//   /scan         sensor_msgs/LaserScan, frame laser (FLASER, ROBOTLASER1, RAWLASER1; RLASER on
//                 /rear_scan, frame rear_laser; RAWLASERk on /scan_k)
//   /ground_truth nav_msgs/Odometry, per TRUEPOS
//   /context      std_msgs/String, per CONTEXT: the line's fields after its name, stamp included
// Header stamps are the messages' times to the nanosecond, the record time is the logger
// timestamp and the publisher (callerid) the host, so converting back gives the same records.
// Written to a temporary name and renamed. Fails on a time a ROS stamp cannot hold (negative or
// beyond 2106) or a file that cannot be written.
Result<bool> WriteRosBag(const std::string& path, const CarmenLog& log);

}  // namespace contextslam::frontend
