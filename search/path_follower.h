#pragma once

#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"
#include "frontend/pose2.h"
#include "search/path_planner.h"

namespace contextslam::search {

struct VelocityCommand {
  double v_mps = 0.0;
  double w_radps = 0.0;
};

struct FollowerOptions {
  double max_speed_mps = 0.4;
  double max_turn_radps = 1.0;
  double lookahead_m = 0.35;  // short: pure pursuit cuts corners by about this much
  double goal_tolerance_m = 0.15;
  // Turn in place first when the carrot is more than this far off the heading.
  double turn_in_place_rad = 0.8;
  double robot_radius_m = 0.25;
  double safety_distance_m = 0.15;  // stop for an obstacle this close to the robot's edge ahead
  // and this far beside its width: an edge grazed while turning onto a corner counts too.
  double side_margin_m = 0.05;
};

// Pure pursuit along a path, with a stop for obstacles in the latest scan.
class PathFollower {
 public:
  explicit PathFollower(const FollowerOptions& options = {}) : options_(options) {}
  void SetPath(Path path);
  const Path& path() const { return path_; }
  // The next waypoint not yet passed (for PathBlocked).
  std::size_t next_index() const { return next_; }
  bool Finished() const;
  // Whether the last Command stopped for an obstacle.
  bool blocked() const { return blocked_; }
  // The command for the robot at 'pose' (the path's frame); 'scan' (laser frame, its mounting
  // in scan.laser_offset), when given, stops the robot for an obstacle within the safety
  // distance in its direction of travel.
  VelocityCommand Command(const frontend::Pose2& pose, const frontend::LaserScan* scan);

 private:
  FollowerOptions options_;
  Path path_;
  std::size_t next_ = 0;
  bool finished_ = true;
  bool blocked_ = false;
};

}  // namespace contextslam::search
