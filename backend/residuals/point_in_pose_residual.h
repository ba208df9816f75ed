#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace contextslam::backend {

// A landmark [x_m, y_m] seen from a pose [x_m, y_m, yaw_rad] (both in the world frame) as a
// point measured in the pose's frame, as g2o's EDGE_SE2_XY:
//   e = R(yaw)ᵀ (l - p_xy) - z                 (metres, in the pose's frame)
//   r = S e,  S = information.llt().matrixU()   (2×2, SᵀS = information)
class PointInPoseResidual {
 public:
  PointInPoseResidual(const Eigen::Vector2d& measured_point_m, const Eigen::Matrix2d& information)
      : measured_point_m_(measured_point_m), sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pose, const T* landmark, T* residuals) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]);
    const T s = sin(pose[2]);
    const T dx = landmark[0] - pose[0];
    const T dy = landmark[1] - pose[1];
    Eigen::Matrix<T, 2, 1> e;
    e(0) = c * dx + s * dy - T(measured_point_m_(0));
    e(1) = -s * dx + c * dy - T(measured_point_m_(1));
    Eigen::Map<Eigen::Matrix<T, 2, 1>> r(residuals);
    r = sqrt_information_.template cast<T>() * e;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& measured_point_m, const Eigen::Matrix2d& information) {
    return new ceres::AutoDiffCostFunction<PointInPoseResidual, 2 /* residuals */, 3 /* pose */, 2 /* landmark */>(
        new PointInPoseResidual(measured_point_m, information));
  }

 private:
  Eigen::Vector2d measured_point_m_;
  Eigen::Matrix2d sqrt_information_;
};

}  // namespace contextslam::backend
