#include "backend/keyframes.h"

#include <cmath>

namespace contextslam::backend {

std::vector<std::size_t> SelectKeyframes(const std::vector<frontend::StampedPose>& trajectory,
                                         const std::vector<frontend::SensorFrame>& frames,
                                         const KeyframeOptions& options) {
  std::vector<std::size_t> keyframes;
  if (trajectory.empty()) return keyframes;
  keyframes.push_back(0);
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const frontend::Pose2 moved = trajectory[keyframes.back()].pose.Between(trajectory[i].pose);
    const bool far =
        std::hypot(moved.x_m, moved.y_m) >= options.distance_m || std::abs(moved.theta_rad) >= options.angle_rad;
    const bool context = options.at_context && i < frames.size() && !frames[i].context.empty();
    if (far || context || i + 1 == trajectory.size()) keyframes.push_back(i);
  }
  return keyframes;
}

std::string KeyframeOptions::Validate() const {
  if (!(distance_m > 0.0)) return "distance_m must be positive";
  if (!(angle_rad > 0.0)) return "angle_rad must be positive";
  return "";
}

}  // namespace contextslam::backend
