#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "backend/residuals/normalize_angle.h"

namespace contextslam::backend {

// Range-bearing residual from a pose [x_m, y_m, yaw_rad] to a landmark [x_m, y_m], both in the
// world frame, against a measured range (m) and bearing (rad, counter-clockwise from the
// pose's x axis):
//   d       = l - p                                       (world frame)
//   e_range = |d| - z_range                               (metres)
//   e_bear  = normalize(atan2(d_y, d_x) - yaw - z_bear)   (radians, in (-pi, pi])
//   r       = S e,  S = information.llt().matrixU()        (2×2, SᵀS = information)
// Undefined (no derivative) when the landmark sits on the pose.
class RangeBearingResidual {
 public:
  RangeBearingResidual(double measured_range_m, double measured_bearing_rad, const Eigen::Matrix2d& information)
      : measured_range_m_(measured_range_m),
        measured_bearing_rad_(measured_bearing_rad),
        sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pose, const T* landmark, T* residuals) const {
    using std::atan2;
    using std::sqrt;
    const T dx = landmark[0] - pose[0];
    const T dy = landmark[1] - pose[1];
    Eigen::Matrix<T, 2, 1> e;
    e(0) = sqrt(dx * dx + dy * dy) - T(measured_range_m_);
    e(1) = NormalizeAngle(atan2(dy, dx) - pose[2] - T(measured_bearing_rad_));
    Eigen::Map<Eigen::Matrix<T, 2, 1>> r(residuals);
    r = sqrt_information_.template cast<T>() * e;
    return true;
  }

  static ceres::CostFunction* Create(double measured_range_m, double measured_bearing_rad,
                                     const Eigen::Matrix2d& information) {
    return new ceres::AutoDiffCostFunction<RangeBearingResidual, 2 /* residuals */, 3 /* pose */, 2 /* landmark */>(
        new RangeBearingResidual(measured_range_m, measured_bearing_rad, information));
  }

 private:
  double measured_range_m_;
  double measured_bearing_rad_;
  Eigen::Matrix2d sqrt_information_;
};

}  // namespace contextslam::backend
