// The residuals of a scan's end points on a smooth likelihood field.
#include "backend/residuals/field_alignment_residual.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "tests/backend/residual_test_helpers.h"
#include "tests/backend/wall_scene.h"

namespace contextslam::backend {
namespace {

constexpr int kRows = 60, kColumns = 80;
// Cells of 0.05 m whose centres are samples: world (x, y) is column 20 x − 0.5, row 20 y − 0.5.
const FieldPlacement kPlacement{20.0, 0.5, 0.5};
using DenseGrid = ceres::Grid2D<double, 1>;
using DenseInterpolator = ceres::BiCubicInterpolator<DenseGrid>;
using Residual = FieldAlignmentResidual<DenseInterpolator>;

// Samples of 'f(row, column)' over the grid, and an interpolator over them.
struct SampledField {
  template <typename F>
  explicit SampledField(F f) : values(kRows * kColumns) {
    for (int r = 0; r < kRows; ++r) {
      for (int c = 0; c < kColumns; ++c) values[r * kColumns + c] = f(r, c);
    }
  }
  std::vector<double> values;
  DenseGrid grid{values.data(), 0, kRows, 0, kColumns};
  DenseInterpolator interpolator{grid};
};

// F falls by 0.02 per column away from column 40, the world line x = 2.025 m: a linear field,
// which bicubic (Catmull-Rom) interpolation reproduces exactly between the samples.
double Ramp(int, int column) { return 1.0 - 0.02 * std::abs(column - 40); }

// Points on a line of the robot frame that a quarter turn maps onto a world line x = const.
const std::vector<Eigen::Vector2d> kLinePoints = {{0.0, 0.3}, {0.2, 0.3}, {0.4, 0.3}, {0.6, 0.3}};

Eigen::VectorXd Evaluate(const SampledField& field, const std::vector<Eigen::Vector2d>& points,
                         const Eigen::Vector3d& pose) {
  std::unique_ptr<ceres::CostFunction> cost(Residual::Create(field.interpolator, kPlacement, points));
  return testing::Residuals(*cost, {pose.data()});
}

TEST(FieldAlignmentResidualTest, IsZeroWhereEveryPointLiesOnTheFieldsPeak) {
  const SampledField field(Ramp);
  // Facing +y, the robot-frame point (a, 0.3) is at world (x − 0.3, y + a): x − 0.3 = 2.025.
  const Eigen::VectorXd r = Evaluate(field, kLinePoints, {2.325, 1.0, M_PI / 2});
  for (int i = 0; i < r.size(); ++i) EXPECT_NEAR(r(i), 0.0, 1e-12) << "point " << i;
}

TEST(FieldAlignmentResidualTest, GivesTheHandComputedValueOneCellOff) {
  const SampledField field(Ramp);
  // 0.05 m further along x is one column: F = 0.98, r = 0.02 / √4 per point.
  const Eigen::VectorXd r = Evaluate(field, kLinePoints, {2.375, 1.0, M_PI / 2});
  for (int i = 0; i < r.size(); ++i) EXPECT_NEAR(r(i), 0.01, 1e-12) << "point " << i;
  // A quarter turn the other way puts the points at x + 0.3 = 2.675 m, 13 columns off the peak.
  const Eigen::VectorXd back = Evaluate(field, kLinePoints, {2.375, 1.0, -M_PI / 2});
  for (int i = 0; i < back.size(); ++i) EXPECT_NEAR(back(i), 0.13, 1e-12) << "point " << i;
}

TEST(FieldAlignmentResidualTest, JacobiansMatchCentralNumericDifferences) {
  // A smooth bump, so that the derivatives vary from point to point.
  const SampledField field(
      [](int r, int c) { return std::exp(-((r - 30.0) * (r - 30.0) + (c - 40.0) * (c - 40.0)) / 300.0); });
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(1.2, 2.8), y(1.0, 2.0), yaw(-M_PI, M_PI), near_pi(-0.05, 0.05),
      offset(-0.6, 0.6);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 12; ++i) points.emplace_back(offset(rng), offset(rng));
  for (int i = 0; i < 8; ++i) {
    // Every point stays inside the samples (4 m × 3 m); half the headings are near ±π.
    const Eigen::Vector3d pose(x(rng), y(rng), i < 4 ? yaw(rng) : M_PI + near_pi(rng));
    std::unique_ptr<ceres::CostFunction> autodiff(Residual::Create(field.interpolator, kPlacement, points));
    const ceres::NumericDiffCostFunction<Residual, ceres::CENTRAL, ceres::DYNAMIC, 3> numeric(
        new Residual(field.interpolator, kPlacement, points), ceres::TAKE_OWNERSHIP, static_cast<int>(points.size()));
    testing::ExpectSameJacobians(*autodiff, numeric, {pose.data()}, 1e-6);
  }
}

// A likelihood field's cells one by one, as ceres::BiCubicInterpolator reads a grid: the
// reference FieldInterpolator must reproduce.
class CellByCell {
 public:
  enum { DATA_DIMENSION = 1 };
  explicit CellByCell(const LikelihoodField& field) : field_(field) {}
  void GetValue(int row, int column, double* value) const {
    const int x = std::clamp(column, 0, field_.width() - 1);
    const int y = std::clamp(row, 0, field_.height() - 1);
    *value = LikelihoodField::UnknownValue(field_.ValueOfCell(x, y));
  }

 private:
  const LikelihoodField& field_;
};

TEST(FieldInterpolatorTest, GivesCeresBicubicValuesAndSlopesAcrossTileBordersUnknownCellsAndTheEdge) {
  const test::Scene scene = test::MakeScene();  // two tiles wide: blocks cross the tile border
  for (const auto unknown :
       {LikelihoodField::Unknown::kUnknownIsMinusOne, LikelihoodField::Unknown::kUnknownKeepsValue}) {
    const LikelihoodField field(scene.grid, 0.0, 0.1, unknown);
    const CellByCell cells(field);
    const ceres::BiCubicInterpolator<CellByCell> reference(cells);
    const FieldInterpolator interpolator(field);
    std::mt19937 rng(3);
    // From 3 cells outside the field on every side: the clamped border too.
    std::uniform_real_distribution<double> row(-3.0, field.height() + 3.0), column(-3.0, field.width() + 3.0);
    for (int i = 0; i < 20000; ++i) {
      const double r = row(rng), c = column(rng);
      double f = 0, dfdr = 0, dfdc = 0, g = 0, dgdr = 0, dgdc = 0;
      reference.Evaluate(r, c, &f, &dfdr, &dfdc);
      interpolator.Evaluate(r, c, &g, &dgdr, &dgdc);
      // The same samples through the same arithmetic: equal to the last bit.
      ASSERT_EQ(f, g) << "at row " << r << ", column " << c;
      ASSERT_EQ(dfdr, dgdr) << "at row " << r << ", column " << c;
      ASSERT_EQ(dfdc, dgdc) << "at row " << r << ", column " << c;
    }
  }
}

}  // namespace
}  // namespace contextslam::backend
