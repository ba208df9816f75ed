#pragma once

#include <string>

#include "frontend/carmen_log.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"
#include "frontend/ros_bag_reader.h"

namespace contextslam::frontend {

enum class LogFormat { kCarmen, kRosBag };

// The format of the log at 'path', from its content (a ROS 1 bag starts with "#ROSBAG V2.0\n";
// anything else is read as a CARMEN log, plain or gzip), whatever its name. Fails on a missing
// or unreadable file, and on a bag of another format version.
Result<LogFormat> DetectLogFormat(const std::string& path);

// Reads the log at 'path' in its format: a CARMEN log with 'options', a bag with 'options' and
// 'topics'.
Result<CarmenLog> ReadLog(const std::string& path, const CarmenReadOptions& options, const BagTopicOptions& topics);

}  // namespace contextslam::frontend
