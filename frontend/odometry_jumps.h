#pragma once

#include <optional>
#include <string>

#include "frontend/carmen_log.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

// The plausibility bound of the CARMEN reader (CarmenReadOptions::max_odometry_jump_m) for a log
// read from elsewhere (a ROS bag), whose messages have no line: in time order, an odometry pose
// (ODOM, or a laser's robot pose) farther than the bound from the previous kept pose of its kind
// is an error naming 'name' and the message's time, or, with options.skip_bad_lines, removed and
// listed in the report (line 0).
std::optional<InputError> RejectOdometryJumps(const std::string& name, const CarmenReadOptions& options,
                                              CarmenLog* log);

}  // namespace contextslam::frontend
