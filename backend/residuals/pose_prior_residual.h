#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "backend/residuals/normalize_angle.h"

namespace contextslam::backend {

// A prior on one pose [x_m, y_m, yaw_rad] in the world frame, against a prior pose given in
// the same frame:
//   e_xy  = p_xy - prior_xy                    (metres, world frame)
//   e_yaw = normalize(p_yaw - prior_yaw)       (radians, in (-pi, pi])
//   r     = S e,  S = information.llt().matrixU()   (SᵀS = information)
class PosePriorResidual {
 public:
  PosePriorResidual(const Eigen::Vector3d& prior_pose, const Eigen::Matrix3d& information)
      : prior_pose_(prior_pose), sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pose, T* residuals) const {
    Eigen::Matrix<T, 3, 1> e;
    e(0) = pose[0] - T(prior_pose_(0));
    e(1) = pose[1] - T(prior_pose_(1));
    e(2) = NormalizeAngle(pose[2] - T(prior_pose_(2)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residuals);
    r = sqrt_information_.template cast<T>() * e;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& prior_pose, const Eigen::Matrix3d& information) {
    return new ceres::AutoDiffCostFunction<PosePriorResidual, 3 /* residuals */, 3 /* pose */>(
        new PosePriorResidual(prior_pose, information));
  }

 private:
  Eigen::Vector3d prior_pose_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace contextslam::backend
