#pragma once

#include <string>

#include <Eigen/Core>

#include "frontend/pose2.h"

namespace contextslam::mapping {

// Range and bearing of a context detection seen from the robot: [r_m, theta_rad].
using RangeBearing = Eigen::Vector2d;

// Noise of the context sensor (R of Eq. 16).
struct ContextSensorNoise {
  double sigma_range_m = 0.05;
  double sigma_bearing_rad = 0.05;
  Eigen::Matrix2d Covariance() const {
    return Eigen::Vector2d(sigma_range_m * sigma_range_m, sigma_bearing_rad * sigma_bearing_rad).asDiagonal();
  }
};

// The planar range and bearing of a detection at 'position_robot_m' (robot frame, z ignored:
// the text is above the laser plane, its footprint is what localises).
RangeBearing ToRangeBearing(const Eigen::Vector3d& position_robot_m);

// Measurement model h of Eq. 14 for a landmark at 'landmark_m' (world) seen from 'pose':
// the Euclidean range ‖ρ − x_xy‖ (Eq. 14 prints its square, which is not a range and would not
// match the measured r) and the bearing atan2(ρ_y − x_y, ρ_x − x_x) − x_θ, wrapped to (−π, π].
RangeBearing PredictRangeBearing(const Eigen::Vector2d& landmark_m, const frontend::Pose2& pose);

// J of Eqs. 16–19: ∂h/∂ρ at 'landmark_m'.
Eigen::Matrix2d MeasurementJacobian(const Eigen::Vector2d& landmark_m, const frontend::Pose2& pose);

// One text landmark of a particle's context map: an EKF over its world position (Section 3.4).
struct ContextLandmark {
  std::string text;
  Eigen::Vector2d mean_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  int observations = 0;

  // A landmark first seen as 'measured' from 'pose': the mean by inverting h, the covariance
  // R propagated through that inversion.
  static ContextLandmark Initialize(const std::string& text, const RangeBearing& measured, const frontend::Pose2& pose,
                                    const ContextSensorNoise& noise);

  // Innovation y (Eq. 15, bearing wrapped) and its covariance Q (Eq. 16) for 'measured'.
  void Innovation(const RangeBearing& measured, const frontend::Pose2& pose, const ContextSensorNoise& noise,
                  Eigen::Vector2d* y, Eigen::Matrix2d* q) const;

  // Squared Mahalanobis distance yᵀ Q⁻¹ y of 'measured' (the d_m of Eq. 11).
  double MahalanobisSquared(const RangeBearing& measured, const frontend::Pose2& pose,
                            const ContextSensorNoise& noise) const;

  // log N(y; 0, Q): the likelihood of 'measured' under this landmark (a factor of Eq. 10).
  double LogLikelihood(const RangeBearing& measured, const frontend::Pose2& pose,
                       const ContextSensorNoise& noise) const;

  // The EKF correction of Eqs. 15–19. The prediction (Eqs. 12–13) is the identity: text does
  // not move. The covariance uses the full Joseph form (I−KJ)Σ(I−KJ)ᵀ + KRKᵀ, which stays
  // symmetric positive definite; Eq. 19 prints (I−KJ)Σ + KRKᵀ, which is not the Joseph form.
  void Update(const RangeBearing& measured, const frontend::Pose2& pose, const ContextSensorNoise& noise);
};

}  // namespace contextslam::mapping
