#include "frontend/odometry_jumps.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace contextslam::frontend {
const Pose2* CarriedOdometryPose(const CarmenMessage& message) {
  if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) return &odometry->odometry.pose;
  if (const auto* laser = std::get_if<CarmenLaser>(&message)) {
    return laser->type == LaserMessageType::kRawLaser ? nullptr : &laser->robot_pose;
  }
  return nullptr;
}

std::string OdometryJumpReason(const std::string& kind, const std::string& where, double jump_m, double max_jump_m) {
  if (jump_m <= max_jump_m) return "";
  char reason[256];
  std::snprintf(reason, sizeof reason,
                "%s odometry pose%s jumps %.6g m from the previous one, beyond the %.3f m a robot can move between "
                "readings (log.max_odometry_jump_m)",
                kind.c_str(), where.c_str(), jump_m, max_jump_m);
  return reason;
}

std::optional<InputError> RejectOdometryJumps(const std::string& name, const CarmenReadOptions& options,
                                              CarmenLog* log) {
  std::map<std::string, Pose2> last_pose;  // by message kind, of the messages kept
  std::vector<CarmenMessage> kept;
  kept.reserve(log->messages.size());
  for (CarmenMessage& message : log->messages) {
    if (const Pose2* pose = CarriedOdometryPose(message)) {
      const std::string kind = std::holds_alternative<CarmenOdometry>(message) ? "ODOM" : "laser";
      const auto last = last_pose.find(kind);
      const double jump =
          last == last_pose.end() ? 0.0 : std::hypot(pose->x_m - last->second.x_m, pose->y_m - last->second.y_m);
      char at[48];
      std::snprintf(at, sizeof at, " at %.6f s", MessageTime(message));
      if (std::string reason = OdometryJumpReason(kind, at, jump, options.max_odometry_jump_m); !reason.empty()) {
        if (!options.skip_bad_lines) return InputError{name, 0, reason};
        log->report.bad_lines.push_back({0, std::move(reason)});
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
