#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <ceres/cubic_interpolation.h>
#include <Eigen/Core>

#include "backend/likelihood_field.h"

namespace contextslam::backend {

// A likelihood field under bicubic interpolation, exactly as ceres::BiCubicInterpolator reads a
// grid whose sample (row, column) is field cell (column, row), an unknown cell by the value it
// keeps (LikelihoodField::UnknownValue), and beyond the field the nearest cell on its border.
// Ceres' interpolator asks for its 16 samples one by one, each a tile lookup; this one reads the
// 4 × 4 block a row span at a time, one lookup per row where the block lies in one tile.
class FieldInterpolator {
 public:
  explicit FieldInterpolator(const LikelihoodField& field) : field_(field) {}

  void Evaluate(double r, double c, double* f, double* dfdr, double* dfdc) const {
    const int row = static_cast<int>(std::floor(r));
    const int col = static_cast<int>(std::floor(c));
    std::array<double, 4> along_rows, row_slopes;  // per row: the value and d/dc at column c
    for (int i = 0; i < 4; ++i) {
      std::array<double, 4> p;
      Block(row - 1 + i, col - 1, p);
      Spline(p, c - col, &along_rows[i], &row_slopes[i]);
    }
    Spline(along_rows, r - row, f, dfdr);
    if (dfdc != nullptr) Spline(row_slopes, r - row, dfdc, nullptr);
  }
  void Evaluate(const double& r, const double& c, double* f) const { Evaluate(r, c, f, nullptr, nullptr); }
  template <typename JetT>
  void Evaluate(const JetT& r, const JetT& c, JetT* f) const {
    double value = 0.0, dfdr = 0.0, dfdc = 0.0;
    Evaluate(r.a, c.a, &value, &dfdr, &dfdc);
    f->a = value;
    f->v = dfdr * r.v + dfdc * c.v;
  }

 private:
  // Samples (row, col) … (row, col + 3), clamped to the field as ceres::Grid2D clamps.
  void Block(int row, int col, std::array<double, 4>& p) const {
    const int y = std::clamp(row, 0, std::max(0, field_.height() - 1));
    if (const float* span = field_.RowSpan(col, col + 3, y)) {
      for (int j = 0; j < 4; ++j) p[j] = LikelihoodField::UnknownValue(span[j]);
      return;
    }
    for (int j = 0; j < 4; ++j) {
      const int x = std::clamp(col + j, 0, std::max(0, field_.width() - 1));
      p[j] = LikelihoodField::UnknownValue(field_.ValueOfCell(x, y));
    }
  }
  // ceres::CubicHermiteSpline (Catmull-Rom) of one dimension, term for term as Ceres computes it
  // (so the values agree to the bit), on plain doubles the compiler keeps in registers.
  static void Spline(const std::array<double, 4>& p, double x, double* f, double* dfdx) {
    const double a = 0.5 * (-p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]);
    const double b = 0.5 * (2.0 * p[0] - 5.0 * p[1] + 4.0 * p[2] - p[3]);
    const double c = 0.5 * (-p[0] + p[2]);
    const double d = p[1];
    if (f != nullptr) *f = d + x * (c + x * (b + x * a));
    if (dfdx != nullptr) *dfdx = c + x * (2.0 * b + 3.0 * a * x);
  }

  const LikelihoodField& field_;
};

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
