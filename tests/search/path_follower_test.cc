#include "search/path_follower.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::search {
namespace {

// A unicycle driven for 'dt_s' by 'command' (exact arc integration is not needed at 20 Hz).
frontend::Pose2 Drive(const frontend::Pose2& pose, const VelocityCommand& command, double dt_s) {
  const double heading = pose.theta_rad + 0.5 * command.w_radps * dt_s;  // midpoint heading
  return {pose.x_m + command.v_mps * std::cos(heading) * dt_s, pose.y_m + command.v_mps * std::sin(heading) * dt_s,
          pose.theta_rad + command.w_radps * dt_s};
}

double DistanceToSegment(const frontend::Pose2& pose, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d p = pose.Translation();
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

// A 181-beam scan over the front half (laser at the robot's centre) seeing nothing but one
// obstacle at 'range_m' along 'bearing_rad'.
frontend::LaserScan ScanWithObstacle(double bearing_rad, double range_m) {
  frontend::LaserScan scan;
  scan.angle_min_rad = -M_PI / 2.0;
  scan.angle_increment_rad = M_PI / 180.0;
  scan.range_min_m = 0.05;
  scan.range_max_m = 10.0;
  scan.ranges_m.assign(181, 10.0f);  // no returns
  const int beam = static_cast<int>(std::lround((bearing_rad - scan.angle_min_rad) / scan.angle_increment_rad));
  scan.ranges_m[beam] = static_cast<float>(range_m);
  return scan;
}

TEST(PathFollowerTest, DrivesAnLShapedPathToTheGoalWithinTheSpeedLimit) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {3.0, 0.0}, {3.0, 2.0}});
  ASSERT_FALSE(follower.Finished());
  frontend::Pose2 pose(0.0, 0.0, 0.0);
  const double dt_s = 0.05;
  double max_speed = 0.0, max_offset = 0.0;
  int steps = 0;
  for (; steps < 2000 && !follower.Finished(); ++steps) {
    const VelocityCommand command = follower.Command(pose, nullptr);
    max_speed = std::max(max_speed, std::abs(command.v_mps));
    EXPECT_LE(std::abs(command.w_radps), 1.0 + 1e-12);
    pose = Drive(pose, command, dt_s);
    max_offset = std::max(max_offset, std::min(DistanceToSegment(pose, {0.0, 0.0}, {3.0, 0.0}),
                                               DistanceToSegment(pose, {3.0, 0.0}, {3.0, 2.0})));
  }
  ASSERT_TRUE(follower.Finished()) << "at " << pose.x_m << ", " << pose.y_m;
  EXPECT_LE(std::hypot(pose.x_m - 3.0, pose.y_m - 2.0), 0.15 + 1e-9);
  EXPECT_LE(max_speed, 0.4 + 1e-12);
  EXPECT_GT(max_speed, 0.35);                 // it does drive at about full speed on the straights
  EXPECT_LT(max_offset, 0.3);                 // the corner is cut, not overshot far
  EXPECT_LT(steps * dt_s, 5.0 / 0.4 + 10.0);  // 5 m at 0.4 m/s, with slack for the turn and the approach
  const VelocityCommand after = follower.Command(pose, nullptr);
  EXPECT_EQ(after.v_mps, 0.0);
  EXPECT_EQ(after.w_radps, 0.0);
}

TEST(PathFollowerTest, TurnsInPlaceTowardsAPathBehindIt) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {-2.0, 0.0}});
  const VelocityCommand command = follower.Command(frontend::Pose2(0.0, 0.0, 0.0), nullptr);
  EXPECT_EQ(command.v_mps, 0.0);
  EXPECT_GT(std::abs(command.w_radps), 0.5);
}

TEST(PathFollowerTest, StopsForAnObstacleAheadButNotForOneBeside) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {3.0, 0.0}});
  const frontend::Pose2 pose(0.0, 0.0, 0.0);

  const frontend::LaserScan ahead = ScanWithObstacle(0.0, 0.3);
  const VelocityCommand stopped = follower.Command(pose, &ahead);
  EXPECT_EQ(stopped.v_mps, 0.0);
  EXPECT_TRUE(follower.blocked());

  const frontend::LaserScan beside = ScanWithObstacle(M_PI / 2.0, 0.3);
  const VelocityCommand driving = follower.Command(pose, &beside);
  EXPECT_GT(driving.v_mps, 0.3);
  EXPECT_FALSE(follower.blocked());

  const frontend::LaserScan far_ahead = ScanWithObstacle(0.0, 1.0);
  EXPECT_GT(follower.Command(pose, &far_ahead).v_mps, 0.3);
}

TEST(PathFollowerTest, ObstacleDistanceCountsFromTheRobotNotTheLaser) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {3.0, 0.0}});
  // The laser sits 0.2 m behind the centre: an obstacle 0.5 m from it is 0.3 m ahead of the robot.
  frontend::LaserScan scan = ScanWithObstacle(0.0, 0.5);
  scan.laser_offset = frontend::Pose2(-0.2, 0.0, 0.0);
  EXPECT_EQ(follower.Command(frontend::Pose2(0.0, 0.0, 0.0), &scan).v_mps, 0.0);
  scan.laser_offset = frontend::Pose2(0.2, 0.0, 0.0);  // now 0.7 m ahead
  EXPECT_GT(follower.Command(frontend::Pose2(0.0, 0.0, 0.0), &scan).v_mps, 0.0);
}

}  // namespace
}  // namespace contextslam::search
