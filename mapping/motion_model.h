#pragma once

#include <random>
#include <string>

#include <Eigen/Core>

#include "frontend/pose2.h"

namespace contextslam::mapping {

// GMapping's odometry noise (Grisetti et al. 2007, and its OpenSLAM code): standard deviations
// that grow with the motion. srr: translation noise per metre of translation; srt: translation
// noise per radian of rotation; str: rotation noise per metre of translation; stt: rotation
// noise per radian of rotation.
struct MotionModelOptions {
  double srr = 0.1;
  double srt = 0.2;
  double str = 0.1;
  double stt = 0.2;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Noise model of an odometry increment 'delta' (the motion in the previous robot frame).
class MotionModel {
 public:
  explicit MotionModel(const MotionModelOptions& options) : options_(options) {}

  // Standard deviations (x_m, y_m, theta_rad) of the noise on 'delta', in the previous robot
  // frame. Never zero, so the prior density below stays finite.
  Eigen::Vector3d NoiseStdDev(const frontend::Pose2& delta) const;

  // 'pose' ⊕ ('delta' + noise): a draw of where the robot went.
  frontend::Pose2 Sample(const frontend::Pose2& pose, const frontend::Pose2& delta, std::mt19937_64& rng) const;

  // log Pr(x | pose, delta) up to a constant: the Gaussian motion prior of a candidate pose 'x'
  // (world frame), with the noise expressed in the frame of 'pose'.
  double LogPrior(const frontend::Pose2& x, const frontend::Pose2& pose, const frontend::Pose2& delta) const;

 private:
  MotionModelOptions options_;
};

}  // namespace contextslam::mapping
