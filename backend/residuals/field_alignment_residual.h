#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <ceres/cubic_interpolation.h>
#include <Eigen/Core>

#include "backend/likelihood_field.h"

namespace contextslam::backend {

// A likelihood field's cells as ceres::BiCubicInterpolator reads them: sample (row, column) is
// field cell (column, row), an unknown cell by the value it keeps (LikelihoodField::UnknownValue),
// and beyond the field the nearest cell on its border, as ceres::Grid2D reads.
class FieldSamples {
 public:
  enum { DATA_DIMENSION = 1 };
  explicit FieldSamples(const LikelihoodField& field) : field_(field) {}
  void GetValue(int row, int column, double* value) const {
    const int x = std::clamp(column, 0, std::max(0, field_.width() - 1));
    const int y = std::clamp(row, 0, std::max(0, field_.height() - 1));
    *value = LikelihoodField::UnknownValue(field_.ValueOfCell(x, y));
  }

 private:
  const LikelihoodField& field_;
};
using FieldInterpolator = ceres::BiCubicInterpolator<FieldSamples>;

// Where a world point falls in a field sampled on a grid: world (x, y) metres is the
// interpolator's row y · inverse_resolution − row_origin, column x · inverse_resolution −
// column_origin.
struct FieldPlacement {
  double inverse_resolution = 20.0;
  double row_origin = 0.0;
  double column_origin = 0.0;
};

// A scan's end points p_i (robot frame) at a pose [x_m, y_m, yaw_rad] on a smooth field F in
// [0, 1] (a likelihood field under bicubic interpolation):
//   r_i = (1 − F(R(yaw) p_i + t)) / √n,   n the number of points,
// so rᵀr is the mean squared misfit whatever the beam count. Autodiff: the interpolator returns
// F's derivatives with its value, so dual numbers cost no more than a Jacobian written out.
// 'Interpolator' is any ceres bicubic interpolator of a 2D grid of samples.
template <typename Interpolator = FieldInterpolator>
class FieldAlignmentResidual {
 public:
  FieldAlignmentResidual(const Interpolator& field, const FieldPlacement& placement,
                         const std::vector<Eigen::Vector2d>& points)
      : field_(field), placement_(placement), points_(points) {}

  template <typename T>
  bool operator()(const T* pose, T* residuals) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]), s = sin(pose[2]);
    const double scale = 1.0 / std::sqrt(static_cast<double>(points_.size()));
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const T x = pose[0] + c * points_[i].x() - s * points_[i].y();
      const T y = pose[1] + s * points_[i].x() + c * points_[i].y();
      T value;
      field_.Evaluate(y * placement_.inverse_resolution - placement_.row_origin,
                      x * placement_.inverse_resolution - placement_.column_origin, &value);
      residuals[i] = scale * (1.0 - value);
    }
    return true;
  }

  static ceres::CostFunction* Create(const Interpolator& field, const FieldPlacement& placement,
                                     const std::vector<Eigen::Vector2d>& points) {
    return new ceres::AutoDiffCostFunction<FieldAlignmentResidual, ceres::DYNAMIC, 3>(
        new FieldAlignmentResidual(field, placement, points), static_cast<int>(points.size()));
  }

 private:
  const Interpolator& field_;
  FieldPlacement placement_;
  const std::vector<Eigen::Vector2d>& points_;
};

}  // namespace contextslam::backend
