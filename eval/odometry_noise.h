#pragma once

#include <random>

#include "eval/world.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// A relative motion of a differential-drive robot as odometry sees it (Probabilistic Robotics,
// Section 5.4): turn by rot1_rad, drive straight trans_m, turn by rot2_rad. A robot backing up
// drives a negative trans_m (as ROS amcl does): read as a half turn, a drive forward and a half
// turn back, the noise on two half turns would throw its odometry about by radians a step.
struct OdometryMotion {
  double rot1_rad = 0.0;
  double trans_m = 0.0;
  double rot2_rad = 0.0;
};

// Below this translation a motion is a turn in place: rot1 is 0 and the turn is all in rot2
// (the heading of a tiny translation is meaningless).
constexpr double kMinTranslationForRot1M = 1e-6;

// The motion that takes 'from' to 'to' (both in one frame); |rot1_rad| ≤ π/2, trans_m < 0 for
// a motion backwards.
OdometryMotion DecomposeMotion(const frontend::Pose2& from, const frontend::Pose2& to);

// 'pose' moved by 'motion': rotate rot1, translate trans along the new heading, rotate rot2.
frontend::Pose2 ApplyMotion(const frontend::Pose2& pose, const OdometryMotion& motion);

// One draw of the odometry motion model (Probabilistic Robotics, Table 5.6, in the variance
// form used by ROS amcl): each component gets zero-mean Gaussian noise with variance
//   rot1:  alpha1·rot1² + alpha2·trans²
//   trans: alpha3·trans² + alpha4·(rot1² + rot2²)
//   rot2:  alpha1·rot2² + alpha2·trans²
OdometryMotion SampleNoisyMotion(const OdometryMotion& motion, const OdometrySettings& settings, std::mt19937_64& rng);

// The variances above for 'motion', in the order rot1, trans, rot2.
Eigen::Vector3d MotionNoiseVariances(const OdometryMotion& motion, const OdometrySettings& settings);

// Dead-reckoning odometry with noise: the odometry frame starts at the robot's true start
// pose, and every true motion step is corrupted by SampleNoisyMotion before it is added.
class OdometryNoise {
 public:
  OdometryNoise(const frontend::Pose2& true_start, const OdometrySettings& settings)
      : settings_(settings), last_true_(true_start), odometry_pose_(true_start) {}

  // Advances the odometry by the noisy version of the true motion to 'true_pose'; returns the
  // new odometry pose.
  const frontend::Pose2& Update(const frontend::Pose2& true_pose, std::mt19937_64& rng);
  const frontend::Pose2& pose() const { return odometry_pose_; }

 private:
  OdometrySettings settings_;
  frontend::Pose2 last_true_;
  frontend::Pose2 odometry_pose_;
};

}  // namespace contextslam::eval
