#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/input_error.h"

namespace contextslam::frontend::perception {

// One camera frame of a recording folder.
struct CameraFrame {
  double timestamp_s = 0.0;
  std::string colour_path;                // <timestamp>.png
  std::optional<std::string> depth_path;  // <timestamp>.depth.png, 16-bit millimetres
};

// The frames of a folder written by an RGB-D recorder: `<timestamp>.png` colour images (the
// timestamp in seconds, as in the log), each with an optional registered `<timestamp>.depth.png`,
// in time order. Other files (intrinsics.yaml) are ignored. Errors: not a folder, a PNG whose
// name is not a timestamp, a depth image without its colour image, no frames.
Result<std::vector<CameraFrame>> ListCameraFrames(const std::string& folder);

}  // namespace contextslam::frontend::perception
