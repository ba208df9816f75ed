#include "eval/route_follower.h"

#include <algorithm>
#include <cmath>

namespace contextslam::eval {

using frontend::NormalizeAngle;
using frontend::Pose2;

Pose2 IntegrateArc(const Pose2& pose, const VelocityCommand& c, double dt_s) {
  const double theta = pose.theta_rad;
  if (std::abs(c.w_radps) < 1e-9) {
    return {pose.x_m + c.v_mps * dt_s * std::cos(theta), pose.y_m + c.v_mps * dt_s * std::sin(theta), theta};
  }
  const double radius = c.v_mps / c.w_radps;
  const double theta_end = theta + c.w_radps * dt_s;
  return {pose.x_m + radius * (std::sin(theta_end) - std::sin(theta)),
          pose.y_m - radius * (std::cos(theta_end) - std::cos(theta)), theta_end};
}

RouteFollower::RouteFollower(std::vector<Eigen::Vector2d> waypoints_m, const Pose2& start,
                             const RouteFollowerOptions& options)
    : waypoints_m_(std::move(waypoints_m)), start_(start), options_(options), pose_(start) {
  finished_ = waypoints_m_.empty();
  AdvanceWaypoints();
}

double RouteFollower::RouteLengthM() const {
  double length = 0.0;
  Eigen::Vector2d previous = start_.Translation();
  for (const auto& w : waypoints_m_) {
    length += (w - previous).norm();
    previous = w;
  }
  return length;
}

void RouteFollower::AdvanceWaypoints() {
  while (!finished_ && (waypoints_m_[next_] - pose_.Translation()).norm() < options_.waypoint_tolerance_m) {
    ++next_;
    if (next_ < waypoints_m_.size()) continue;
    if (!options_.repeat || waypoints_m_.size() < 2) {
      finished_ = true;
    } else {
      std::reverse(waypoints_m_.begin(), waypoints_m_.end());
      next_ = 1;
    }
  }
}

void RouteFollower::SetPose(const Pose2& pose) {
  pose_ = pose;
  AdvanceWaypoints();
}

VelocityCommand RouteFollower::Step(double dt_s) {
  VelocityCommand c;
  if (finished_) return c;
  const Eigen::Vector2d to_target = waypoints_m_[next_] - pose_.Translation();
  const double distance = to_target.norm();
  const double error = NormalizeAngle(std::atan2(to_target.y(), to_target.x()) - pose_.theta_rad);
  const double w_max = options_.max_turn_rate_radps;
  // Turn no further than the error within this step.
  const double w_limit = std::min(w_max, std::abs(error) / dt_s);
  c.w_radps = std::clamp(options_.heading_gain * error, -w_limit, w_limit);
  if (std::abs(error) <= options_.turn_in_place_rad) {
    c.v_mps = std::min(options_.speed_mps, distance / dt_s);
  }
  const Pose2 next = IntegrateArc(pose_, c, dt_s);
  distance_m_ += (next.Translation() - pose_.Translation()).norm();
  pose_ = next;
  AdvanceWaypoints();
  return c;
}

}  // namespace contextslam::eval
