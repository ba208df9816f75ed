#include "frontend/log_format.h"

#include <cstdio>
#include <cstring>
#include <memory>

#include "frontend/odometry_jumps.h"

namespace contextslam::frontend {

Result<LogFormat> DetectLogFormat(const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return InputError{path, 0, std::string("cannot open: ") + std::strerror(errno)};
  char head[13] = {};
  const std::size_t read = std::fread(head, 1, sizeof head, file.get());
  const std::string start(head, read);
  if (start == "#ROSBAG V2.0\n") return LogFormat::kRosBag;
  if (start.rfind("#ROSBAG V", 0) == 0) {
    return InputError{path, 0, "a ROS bag of format " + start.substr(9, 3) + "; only version 2.0 (ROS 1) is read"};
  }
  return LogFormat::kCarmen;
}

Result<CarmenLog> ReadLog(const std::string& path, const CarmenReadOptions& options, const BagTopicOptions& topics) {
  const Result<LogFormat> format = DetectLogFormat(path);
  if (!format) return format.error();
  if (format.value() == LogFormat::kRosBag) {
    Result<CarmenLog> log = ReadRosBag(path, options, topics);
    if (!log) return log;
    if (auto jump = RejectOdometryJumps(path, options, &log.value())) return *jump;
    return log;
  }
  return ReadCarmenLog(path, options);
}

}  // namespace contextslam::frontend
