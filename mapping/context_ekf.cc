#include "mapping/context_ekf.h"

#include <cmath>

#include <Eigen/Dense>

namespace contextslam::mapping {

RangeBearing ToRangeBearing(const Eigen::Vector3d& p) { return {std::hypot(p.x(), p.y()), std::atan2(p.y(), p.x())}; }

RangeBearing PredictRangeBearing(const Eigen::Vector2d& landmark_m, const frontend::Pose2& pose) {
  const double dx = landmark_m.x() - pose.x_m, dy = landmark_m.y() - pose.y_m;
  return {std::hypot(dx, dy), frontend::NormalizeAngle(std::atan2(dy, dx) - pose.theta_rad)};
}

Eigen::Matrix2d MeasurementJacobian(const Eigen::Vector2d& landmark_m, const frontend::Pose2& pose) {
  const double dx = landmark_m.x() - pose.x_m, dy = landmark_m.y() - pose.y_m;
  const double q = std::max(dx * dx + dy * dy, 1e-12);
  const double r = std::sqrt(q);
  Eigen::Matrix2d j;
  j << dx / r, dy / r, -dy / q, dx / q;
  return j;
}

ContextLandmark ContextLandmark::Initialize(const std::string& text, const RangeBearing& measured,
                                            const frontend::Pose2& pose, const ContextSensorNoise& noise) {
  ContextLandmark landmark;
  landmark.text = text;
  const double angle = pose.theta_rad + measured.y();
  const double r = measured.x();
  landmark.mean_m = {pose.x_m + r * std::cos(angle), pose.y_m + r * std::sin(angle)};
  Eigen::Matrix2d g;  // ∂ρ/∂(r, θ)
  g << std::cos(angle), -r * std::sin(angle), std::sin(angle), r * std::cos(angle);
  landmark.covariance = g * noise.Covariance() * g.transpose();
  // A detection straight at the robot would give a singular covariance.
  landmark.covariance += Eigen::Matrix2d::Identity() * 1e-6;
  landmark.observations = 1;
  return landmark;
}

void ContextLandmark::Innovation(const RangeBearing& measured, const frontend::Pose2& pose,
                                 const ContextSensorNoise& noise, Eigen::Vector2d* y, Eigen::Matrix2d* q) const {
  const RangeBearing predicted = PredictRangeBearing(mean_m, pose);
  *y = measured - predicted;
  (*y)(1) = frontend::NormalizeAngle((*y)(1));
  const Eigen::Matrix2d j = MeasurementJacobian(mean_m, pose);
  *q = j * covariance * j.transpose() + noise.Covariance();
}

double ContextLandmark::MahalanobisSquared(const RangeBearing& measured, const frontend::Pose2& pose,
                                           const ContextSensorNoise& noise) const {
  Eigen::Vector2d y;
  Eigen::Matrix2d q;
  Innovation(measured, pose, noise, &y, &q);
  return y.dot(q.ldlt().solve(y));
}

double ContextLandmark::LogLikelihood(const RangeBearing& measured, const frontend::Pose2& pose,
                                      const ContextSensorNoise& noise) const {
  Eigen::Vector2d y;
  Eigen::Matrix2d q;
  Innovation(measured, pose, noise, &y, &q);
  return -0.5 * y.dot(q.ldlt().solve(y)) - 0.5 * std::log((2.0 * M_PI) * (2.0 * M_PI) * q.determinant());
}

void ContextLandmark::Update(const RangeBearing& measured, const frontend::Pose2& pose,
                             const ContextSensorNoise& noise) {
  Eigen::Vector2d y;
  Eigen::Matrix2d q;
  Innovation(measured, pose, noise, &y, &q);
  const Eigen::Matrix2d j = MeasurementJacobian(mean_m, pose);
  const Eigen::Matrix2d k = covariance * j.transpose() * q.inverse();  // Eq. 17
  mean_m += k * y;                                                     // Eq. 18
  const Eigen::Matrix2d i_kj = Eigen::Matrix2d::Identity() - k * j;
  covariance = i_kj * covariance * i_kj.transpose() + k * noise.Covariance() * k.transpose();  // Eq. 19
  covariance = 0.5 * (covariance + covariance.transpose());
  ++observations;
}

}  // namespace contextslam::mapping
