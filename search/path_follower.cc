#include "search/path_follower.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "search/scan_corridor.h"

namespace contextslam::search {
namespace {

// Below this distance to the goal the speed ramps down linearly (v = gain * distance), so the
// robot does not overshoot the tolerance; a floor keeps it from creeping forever.
constexpr double kGoalSlowdownGain = 0.8;  // 1/s
constexpr double kMinApproachSpeedMps = 0.05;
// Heading gain of the turn in place, 1/s.
constexpr double kTurnGain = 1.5;

// The point where the circle of radius 'radius' around 'p' leaves segment a–b, or b when the
// circle does not reach the segment's far part.
Eigen::Vector2d CircleExit(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
                           double radius) {
  const Eigen::Vector2d d = b - a, f = a - p;
  const double qa = d.squaredNorm();
  if (qa <= 0.0) return b;
  const double qb = 2.0 * f.dot(d), qc = f.squaredNorm() - radius * radius;
  const double discriminant = qb * qb - 4.0 * qa * qc;
  if (discriminant < 0.0) return b;
  const double t = (-qb + std::sqrt(discriminant)) / (2.0 * qa);
  if (t < 0.0 || t > 1.0) return b;
  return a + t * d;
}

}  // namespace

void PathFollower::SetPath(Path path) {
  path_ = std::move(path);
  next_ = path_.size() > 1 ? 1 : 0;
  finished_ = path_.empty();
  blocked_ = false;
}

bool PathFollower::Finished() const { return finished_; }

VelocityCommand PathFollower::Command(const frontend::Pose2& pose, const frontend::LaserScan* scan) {
  blocked_ = false;
  if (finished_ || path_.empty()) return {};
  const Eigen::Vector2d p = pose.Translation();
  const double to_goal = (path_.back() - p).norm();
  if (to_goal <= options_.goal_tolerance_m) {
    finished_ = true;
    return {};
  }

  // Waypoints inside the lookahead circle are passed; the carrot is where the circle leaves
  // the path on the segment into the next one.
  while (next_ + 1 < path_.size() && (path_[next_] - p).norm() < options_.lookahead_m) ++next_;
  const Eigen::Vector2d carrot =
      next_ == 0 ? path_[0] : CircleExit(path_[next_ - 1], path_[next_], p, options_.lookahead_m);

  const Eigen::Vector2d to_carrot = carrot - p;
  const double alpha = frontend::NormalizeAngle(std::atan2(to_carrot.y(), to_carrot.x()) - pose.theta_rad);
  VelocityCommand command;
  if (std::abs(alpha) > options_.turn_in_place_rad) {
    command.w_radps = std::clamp(kTurnGain * alpha, -options_.max_turn_radps, options_.max_turn_radps);
  } else {
    // Pure pursuit (Coulter 1992): the arc through the carrot has curvature 2 sin(alpha) / L.
    const double distance = std::max(to_carrot.norm(), 1e-6);
    const double curvature = 2.0 * std::sin(alpha) / distance;
    double v = std::min(options_.max_speed_mps, std::max(kMinApproachSpeedMps, kGoalSlowdownGain * to_goal));
    if (std::abs(v * curvature) > options_.max_turn_radps) v = options_.max_turn_radps / std::abs(curvature);
    command.v_mps = v;
    command.w_radps = v * curvature;
  }

  // An obstacle beyond the goal does not stop the robot: it stops at the goal first (a goal
  // near a wall is closer to it than the safety distance).
  const double reach =
      std::min(options_.robot_radius_m + options_.safety_distance_m, to_goal + options_.robot_radius_m);
  if (command.v_mps > 0.0 && scan != nullptr &&
      FreeCorridorLength(*scan, 0.0, options_.robot_radius_m + options_.side_margin_m) <= reach) {
    // Stopped, it turns on the spot towards the carrot: an obstacle beside the path (a corner
    // the robot came too close to) then leaves the way ahead, while one on the path stays.
    command.v_mps = 0.0;
    command.w_radps = std::clamp(kTurnGain * alpha, -options_.max_turn_radps, options_.max_turn_radps);
    blocked_ = true;
  }
  return command;
}

}  // namespace contextslam::search
