#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"

namespace contextslam::backend {

struct KeyframeOptions {
  // A new keyframe once the robot moved this far or turned this much since the last one.
  double distance_m = 0.5;
  double angle_rad = 0.25;
  // Frames carrying context observations are keyframes too, so that every detection hangs on a
  // graph node a scan period away at most.
  bool at_context = true;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Indices into 'trajectory' (one pose per frame of 'frames') of the keyframes: the first frame,
// every frame past the distance or angle of the previous keyframe, the frames with context
// (when at_context), and the last frame.
std::vector<std::size_t> SelectKeyframes(const std::vector<frontend::StampedPose>& trajectory,
                                         const std::vector<frontend::SensorFrame>& frames,
                                         const KeyframeOptions& options);

}  // namespace contextslam::backend
