#pragma once

#include <cmath>

#include <Eigen/Core>

namespace contextslam::frontend {

// Wraps 'angle_rad' to (-pi, pi].
inline double NormalizeAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

// A rigid 2D pose: position (x_m, y_m) and heading theta_rad of a frame B in a frame A.
// Composition follows SE(2): (A_T_B * B_T_C) = A_T_C.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;

  Pose2() = default;
  Pose2(double x, double y, double theta) : x_m(x), y_m(y), theta_rad(NormalizeAngle(theta)) {}

  Eigen::Vector2d Translation() const { return {x_m, y_m}; }

  // this ⊕ other: 'other' is expressed in this pose's frame.
  Pose2 Compose(const Pose2& other) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {x_m + c * other.x_m - s * other.y_m, y_m + s * other.x_m + c * other.y_m, theta_rad + other.theta_rad};
  }

  // The pose that maps this frame back: Compose(Inverse()) is the identity.
  Pose2 Inverse() const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {-c * x_m - s * y_m, s * x_m - c * y_m, -theta_rad};
  }

  // ⊖: the pose of 'other' expressed in this pose's frame, Inverse() ⊕ other.
  Pose2 Between(const Pose2& other) const { return Inverse().Compose(other); }

  // A point given in this pose's frame, expressed in the parent frame.
  Eigen::Vector2d TransformPoint(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {x_m + c * p.x() - s * p.y(), y_m + s * p.x() + c * p.y()};
  }
};

// Linear interpolation between two poses, 't' in [0, 1], the heading along the shorter arc.
inline Pose2 Interpolate(const Pose2& a, const Pose2& b, double t) {
  return {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m),
          a.theta_rad + t * NormalizeAngle(b.theta_rad - a.theta_rad)};
}

}  // namespace contextslam::frontend
