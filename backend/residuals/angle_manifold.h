#pragma once

#include <ceres/autodiff_manifold.h>
#include <ceres/manifold.h>

#include "backend/residuals/normalize_angle.h"

namespace contextslam::backend {

// The circle S¹ for a yaw in radians, as a ceres::AutoDiffManifold functor (Ceres 2.1 has no
// AngleManifold; compare Ceres' examples/slam/pose_graph_2d/angle_manifold.h):
//   Plus(x, delta)  = normalize(x + delta)
//   Minus(y, x)     = normalize(y - x)
// with normalize to (-pi, pi], so Minus(Plus(x, delta), x) = delta for |delta| < pi.
struct AngleManifold {
  template <typename T>
  bool Plus(const T* x_rad, const T* delta_rad, T* x_plus_delta_rad) const {
    *x_plus_delta_rad = NormalizeAngle(*x_rad + *delta_rad);
    return true;
  }

  template <typename T>
  bool Minus(const T* y_rad, const T* x_rad, T* y_minus_x_rad) const {
    *y_minus_x_rad = NormalizeAngle(*y_rad - *x_rad);
    return true;
  }

  static ceres::Manifold* Create() {
    return new ceres::AutoDiffManifold<AngleManifold, 1 /* ambient */, 1 /* tangent */>;
  }
};

// A pose block [x_m, y_m, yaw_rad]: R² for the position times AngleManifold for the yaw.
//   Plus([x, y, yaw], [dx, dy, dyaw]) = [x + dx, y + dy, normalize(yaw + dyaw)]
//   Minus(b, a)                       = [b.x - a.x, b.y - a.y, normalize(b.yaw - a.yaw)]
// (the increment is in the world frame, as for separate x, y and yaw blocks).
struct PoseManifold {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    x_plus_delta[0] = x[0] + delta[0];
    x_plus_delta[1] = x[1] + delta[1];
    return AngleManifold().Plus(x + 2, delta + 2, x_plus_delta + 2);
  }

  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    y_minus_x[0] = y[0] - x[0];
    y_minus_x[1] = y[1] - x[1];
    return AngleManifold().Minus(y + 2, x + 2, y_minus_x + 2);
  }

  static ceres::Manifold* Create() {
    return new ceres::AutoDiffManifold<PoseManifold, 3 /* ambient */, 3 /* tangent */>;
  }
};

}  // namespace contextslam::backend
