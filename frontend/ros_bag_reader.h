#pragma once

#include <string>

#include "frontend/carmen_log.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

// Which topics and frames of a ROS 1 bag hold the robot's data.
struct BagTopicOptions {
  // sensor_msgs/LaserScan. Empty: the bag's only LaserScan topic (several are an error that
  // lists them).
  std::string scan_topic;
  // nav_msgs/Odometry. Empty: the bag's only Odometry topic other than 'truth_topic'; with none,
  // the odometry is the /tf transform from 'odom_frame' to 'base_frame'.
  std::string odom_topic;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // std_msgs/String, each message one CONTEXT payload (DESIGN.md). Empty: /context when the
  // bag has it.
  std::string context_topic;
  // nav_msgs/Odometry ground truth, read as TRUEPOS when the bag has it.
  std::string truth_topic = "/ground_truth";
};

// Reads a ROS 1 bag into the same form as a CARMEN log, so that the rest of the program sees no
// difference: every scan becomes a laser message with the robot's odometry pose at its header
// stamp (interpolated) and the laser's mounting from /tf_static or /tf (base frame to the scan's
// frame_id); odometry messages become ODOM, ground truth TRUEPOS, context strings CONTEXT.
// Ranges: NaN, -inf and readings below range_min are invalid (written as 0), +inf and readings
// at or above range_max are no-returns. Messages are put in header-stamp order within
// 'options.reorder_window_s', as a CARMEN log's lines are. A scan whose geometry is a FLASER's
// (-90° + i·180°/N, no mounting offset) reads as FLASER, any other as ROBOTLASER1.
// Fails, naming the file, the topic and the message time where they apply, on a bag that
// cannot be read (truncated, corrupt, unindexed), a missing or ambiguous topic, a topic of the
// wrong type, a missing transform, or a message out of order beyond the window.
Result<CarmenLog> ReadRosBag(const std::string& path, const CarmenReadOptions& options, const BagTopicOptions& topics);

}  // namespace contextslam::frontend
