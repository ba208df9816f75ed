#pragma once

#include <cmath>

#include <ceres/jet.h>

namespace contextslam::backend {

// Wraps 'angle_rad' to (-pi, pi] for a double or a ceres::Jet, so residuals can use it inside
// an autodiff template: angle - 2 pi * ceil((angle - pi) / (2 pi)). The derivative is 1 away
// from the wrap point (ceil has zero derivative).
template <typename T>
inline T NormalizeAngle(const T& angle_rad) {
  using std::ceil;
  const T two_pi(2.0 * M_PI);
  return angle_rad - two_pi * ceil((angle_rad - T(M_PI)) / two_pi);
}

}  // namespace contextslam::backend
