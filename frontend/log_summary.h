#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frontend/input_error.h"

namespace contextslam::frontend {

// What a log holds, for `contextslam info`: its message streams and the geometry of its lasers.
struct LogSummary {
  struct Stream {
    std::string name;  // a bag topic, or a CARMEN message name
    std::string type;  // the message type (a bag's), or empty
    std::size_t count = 0;
    double first_s = 0.0, last_s = 0.0;  // bag: record times; CARMEN: message timestamps
  };
  struct Laser {
    std::string stream;
    std::string frame;  // the scan's frame_id (bags), or empty
    std::size_t beams = 0;
    double angle_min_rad = 0.0, angle_increment_rad = 0.0;
    double range_min_m = 0.0, range_max_m = 0.0;  // range_max: the no-return range
  };
  std::string format;  // "ROS 1 bag" or "CARMEN log"
  std::vector<Stream> streams;
  std::vector<Laser> lasers;
  double start_s = 0.0, end_s = 0.0;
};

// The summary of the log at 'path', in either format (see DetectLogFormat).
Result<LogSummary> SummarizeLog(const std::string& path);

// The summary of a ROS 1 bag; counts and times come from its index, a scan's geometry from the
// first message of each LaserScan topic.
Result<LogSummary> SummarizeRosBag(const std::string& path);

// The summary as a table, one line per stream and per laser.
std::string FormatLogSummary(const LogSummary& summary);

}  // namespace contextslam::frontend
