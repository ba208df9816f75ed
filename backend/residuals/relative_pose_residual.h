#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "backend/residuals/normalize_angle.h"

namespace contextslam::backend {

// SE(2) relative-pose residual between poses a and b, blocks [x_m, y_m, yaw_rad] in the world
// frame, against a measurement z = a ⊖ b (b's pose expressed in a's frame), as in Ceres'
// examples/slam/pose_graph_2d/pose_graph_2d_error_term.h:
//   e_xy  = R(yaw_a)ᵀ (p_b - p_a) - z_xy                 (metres, in a's frame)
//   e_yaw = normalize(yaw_b - yaw_a - z_yaw)             (radians, in (-pi, pi])
//   r     = S e,  S = information.llt().matrixU(),  so SᵀS = information and rᵀr = eᵀ Ω e
// (upper factor: exact also for a non-diagonal information, ceres-solver issue #449).
class RelativePoseResidual {
 public:
  RelativePoseResidual(const Eigen::Vector3d& measured_a_b, const Eigen::Matrix3d& information)
      : measured_a_b_(measured_a_b), sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pose_a, const T* pose_b, T* residuals) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose_a[2]);
    const T s = sin(pose_a[2]);
    const T dx = pose_b[0] - pose_a[0];
    const T dy = pose_b[1] - pose_a[1];
    Eigen::Matrix<T, 3, 1> e;
    e(0) = c * dx + s * dy - T(measured_a_b_(0));
    e(1) = -s * dx + c * dy - T(measured_a_b_(1));
    e(2) = NormalizeAngle(pose_b[2] - pose_a[2] - T(measured_a_b_(2)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residuals);
    r = sqrt_information_.template cast<T>() * e;
    return true;
  }

  // 'measured_a_b' = [dx_m, dy_m, dyaw_rad] of b in a's frame; 'information' = inverse covariance.
  static ceres::CostFunction* Create(const Eigen::Vector3d& measured_a_b, const Eigen::Matrix3d& information) {
    return new ceres::AutoDiffCostFunction<RelativePoseResidual, 3 /* residuals */, 3 /* pose_a */, 3 /* pose_b */>(
        new RelativePoseResidual(measured_a_b, information));
  }

 private:
  Eigen::Vector3d measured_a_b_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace contextslam::backend
