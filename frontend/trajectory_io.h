#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "frontend/input_error.h"
#include "frontend/pose2.h"

namespace contextslam::frontend {

struct StampedPose {
  double timestamp_s = 0.0;
  Pose2 pose;
};

// TUM trajectory text: one "timestamp x y z qx qy qz qw" line per pose, z = 0 and the heading
// as a rotation about z. Timestamps keep microseconds, so they match the log's scan stamps.
std::string FormatTum(const std::vector<StampedPose>& trajectory);

// Reads TUM text ('name' stands for the file in errors); '#' lines are comments. The heading
// is the rotation's angle about z.
Result<std::vector<StampedPose>> ParseTum(std::string_view text, const std::string& name);

}  // namespace contextslam::frontend
