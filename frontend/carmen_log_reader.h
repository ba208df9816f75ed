#pragma once

#include <string>
#include <string_view>

#include "frontend/carmen_line_parser.h"
#include "frontend/carmen_log.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

struct CarmenReadOptions {
  LaserReadingOptions laser;
  // Messages reach the mapper in time order. Real logs are written slightly out of order
  // (Intel's scans step back by up to 0.9 s; FR079 stamps each scan before the ODOM line that
  // precedes it), so messages are sorted within a window of this many seconds; a message older
  // than the newest one by more than this is a bad line.
  double reorder_window_s = 2.0;
  // Keep the file's order (no sorting, no window).
  bool file_order = false;
  // Any message stamped earlier than the previous one of its kind is a bad line.
  bool strict = false;
  // The farthest the robot may move between two consecutive odometry poses of one message type
  // (ODOM, or the robot pose of a laser), metres: a longer step is a corrupt pose, a bad line.
  // Real logs step a few decimetres (Intel, FR079, FR-Clinic: at most 0.33 m).
  double max_odometry_jump_m = 10.0;
  // Skip bad lines (counted and listed in the report) instead of failing on the first.
  bool skip_bad_lines = false;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Reads a CARMEN log (plain or .gz). Fails with file, line and reason on the first bad line
// unless options.skip_bad_lines; fails on a missing, empty or binary file, and on a log that
// holds no message contextslam uses.
Result<CarmenLog> ReadCarmenLog(const std::string& path, const CarmenReadOptions& options);

// The same on text already in memory; 'name' stands for the file in errors.
Result<CarmenLog> ParseCarmenLog(std::string_view text, const std::string& name, const CarmenReadOptions& options);

}  // namespace contextslam::frontend
