#include "frontend/odometry_jumps.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace contextslam::frontend {
namespace {

// The message's kind and odometry pose, when it carries one.
const Pose2* OdometryPose(const CarmenMessage& message, const char** kind) {
  if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) {
    *kind = "ODOM";
    return &odometry->odometry.pose;
  }
  if (const auto* laser = std::get_if<CarmenLaser>(&message)) {
    *kind = "laser";
    return &laser->robot_pose;
  }
  return nullptr;
}

}  // namespace

std::optional<InputError> RejectOdometryJumps(const std::string& name, const CarmenReadOptions& options,
                                              CarmenLog* log) {
  std::map<std::string, Pose2> last_pose;
  std::vector<CarmenMessage> kept;
  kept.reserve(log->messages.size());
  for (CarmenMessage& message : log->messages) {
    const char* kind = "";
    const Pose2* pose = OdometryPose(message, &kind);
    if (pose != nullptr) {
      const auto last = last_pose.find(kind);
      const double jump =
          last == last_pose.end() ? 0.0 : std::hypot(pose->x_m - last->second.x_m, pose->y_m - last->second.y_m);
      if (jump > options.max_odometry_jump_m) {
        char reason[256];
        std::snprintf(reason, sizeof reason,
                      "the %s odometry pose at %.6f s jumps %.6g m from the previous one, beyond the %.3f m a robot "
                      "can move between readings (log.max_odometry_jump_m)",
                      kind, MessageTime(message), jump, options.max_odometry_jump_m);
        if (!options.skip_bad_lines) return InputError{name, 0, reason};
        log->report.bad_lines.push_back({0, reason});
        continue;
      }
      last_pose[kind] = *pose;
    }
    kept.push_back(std::move(message));
  }
  log->messages = std::move(kept);
  return std::nullopt;
}

}  // namespace contextslam::frontend
