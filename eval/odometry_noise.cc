#include "eval/odometry_noise.h"

#include <cmath>

namespace contextslam::eval {

using frontend::NormalizeAngle;
using frontend::Pose2;

OdometryMotion DecomposeMotion(const Pose2& from, const Pose2& to) {
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  OdometryMotion m;
  m.trans_m = std::hypot(dx, dy);
  m.rot1_rad = m.trans_m < kMinTranslationForRot1M ? 0.0 : NormalizeAngle(std::atan2(dy, dx) - from.theta_rad);
  if (std::abs(m.rot1_rad) > M_PI / 2.0) {  // backwards
    m.rot1_rad = NormalizeAngle(m.rot1_rad - M_PI);
    m.trans_m = -m.trans_m;
  }
  m.rot2_rad = NormalizeAngle(to.theta_rad - from.theta_rad - m.rot1_rad);
  return m;
}

Pose2 ApplyMotion(const Pose2& pose, const OdometryMotion& m) {
  const double heading = pose.theta_rad + m.rot1_rad;
  return {pose.x_m + m.trans_m * std::cos(heading), pose.y_m + m.trans_m * std::sin(heading), heading + m.rot2_rad};
}

Eigen::Vector3d MotionNoiseVariances(const OdometryMotion& m, const OdometrySettings& s) {
  const double r1 = m.rot1_rad * m.rot1_rad, t = m.trans_m * m.trans_m, r2 = m.rot2_rad * m.rot2_rad;
  return {s.alpha[0] * r1 + s.alpha[1] * t, s.alpha[2] * t + s.alpha[3] * (r1 + r2), s.alpha[0] * r2 + s.alpha[1] * t};
}

OdometryMotion SampleNoisyMotion(const OdometryMotion& m, const OdometrySettings& s, std::mt19937_64& rng) {
  const Eigen::Vector3d variance = MotionNoiseVariances(m, s);
  std::normal_distribution<double> unit(0.0, 1.0);
  OdometryMotion noisy;
  noisy.rot1_rad = m.rot1_rad + std::sqrt(variance[0]) * unit(rng);
  noisy.trans_m = m.trans_m + std::sqrt(variance[1]) * unit(rng);
  noisy.rot2_rad = m.rot2_rad + std::sqrt(variance[2]) * unit(rng);
  return noisy;
}

const Pose2& OdometryNoise::Update(const Pose2& true_pose, std::mt19937_64& rng) {
  const OdometryMotion noisy = SampleNoisyMotion(DecomposeMotion(last_true_, true_pose), settings_, rng);
  odometry_pose_ = ApplyMotion(odometry_pose_, noisy);
  last_true_ = true_pose;
  return odometry_pose_;
}

}  // namespace contextslam::eval
