#pragma once

#include <vector>

#include <Eigen/Core>

#include "frontend/pose2.h"

namespace contextslam::eval {

struct RouteFollowerOptions {
  double speed_mps = 0.4;            // cruise speed
  double max_turn_rate_radps = 1.0;  // angular velocity limit
  double heading_gain = 2.0;         // angular velocity per radian of heading error, 1/s
  double turn_in_place_rad = 0.35;   // larger heading errors are turned out on the spot
  double waypoint_tolerance_m = 0.05;
  // At the route's end, drive it again backwards (and so on) instead of stopping.
  bool repeat = false;
};

// Velocity command of a differential-drive robot: forward m/s, counter-clockwise rad/s.
struct VelocityCommand {
  double v_mps = 0.0;
  double w_radps = 0.0;
};

// Drives a robot (world frame) through a list of waypoints with a simple controller: turn on
// the spot towards the next waypoint when the heading error is large, otherwise drive at cruise
// speed with a proportional heading correction, so the path stays close to the straight
// segments between waypoints.
class RouteFollower {
 public:
  RouteFollower(std::vector<Eigen::Vector2d> waypoints_m, const frontend::Pose2& start,
                const RouteFollowerOptions& options);

  // Computes the command for the current pose, moves the robot along the exact arc for 'dt_s'
  // and returns the command.
  VelocityCommand Step(double dt_s);

  // Where the robot really is, when something else moves it (a closed-loop world, whose walls
  // and people may stop it): the next Step steers from there.
  void SetPose(const frontend::Pose2& pose);

  bool Finished() const { return finished_; }
  const frontend::Pose2& pose() const { return pose_; }
  double DistanceTravelledM() const { return distance_m_; }
  // The length of the route's polyline from the start pose through every waypoint, metres.
  double RouteLengthM() const;

 private:
  void AdvanceWaypoints();

  std::vector<Eigen::Vector2d> waypoints_m_;
  frontend::Pose2 start_;
  RouteFollowerOptions options_;
  frontend::Pose2 pose_;
  std::size_t next_ = 0;
  bool finished_ = false;
  double distance_m_ = 0.0;
};

// The pose after moving with constant 'command' for 'dt_s' from 'pose' (exact arc).
frontend::Pose2 IntegrateArc(const frontend::Pose2& pose, const VelocityCommand& command, double dt_s);

}  // namespace contextslam::eval
