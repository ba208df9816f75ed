#pragma once

#include <optional>
#include <string>

#include "frontend/carmen_log.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

// The odometry pose a message carries: an ODOM's, or a laser's robot pose (not RAWLASER's, which
// is interpolated from the ODOM stream); null for other messages.
const Pose2* CarriedOdometryPose(const CarmenMessage& message);

// Why a step of 'jump_m' to an odometry pose of 'kind' (a message name) from the previous one is a
// bad reading, or "" when it is within 'max_jump_m'; 'where' (" at 12.5 s", or "") places the pose.
std::string OdometryJumpReason(const std::string& kind, const std::string& where, double jump_m, double max_jump_m);

// The plausibility bound of the CARMEN reader (CarmenReadOptions::max_odometry_jump_m) for a log
// read from elsewhere (a ROS bag), whose messages have no line: in time order, an odometry pose
// (ODOM, or a laser's robot pose) farther than the bound from the previous kept pose of its kind
// is an error naming 'name' and the message's time, or, with options.skip_bad_lines, removed and
// listed in the report (line 0).
std::optional<InputError> RejectOdometryJumps(const std::string& name, const CarmenReadOptions& options,
                                              CarmenLog* log);

}  // namespace contextslam::frontend
