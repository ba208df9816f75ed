// The range-bearing residual from a pose to a landmark.
#include "backend/residuals/range_bearing_residual.h"

#include <cmath>
#include <memory>
#include <random>

#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "tests/backend/residual_test_helpers.h"

namespace contextslam::backend {
namespace {

using testing::DegToRad;

Eigen::VectorXd Evaluate(double range_m, double bearing_rad, const Eigen::Matrix2d& information,
                         const Eigen::Vector3d& pose, const Eigen::Vector2d& landmark) {
  std::unique_ptr<ceres::CostFunction> cost(RangeBearingResidual::Create(range_m, bearing_rad, information));
  return testing::Residuals(*cost, {pose.data(), landmark.data()});
}

TEST(RangeBearingResidualTest, IsZeroAtTheTrueConfiguration) {
  // Landmark at range r and bearing b from the pose: l = p + r (cos(yaw + b), sin(yaw + b)).
  const double yaws[] = {0.3, M_PI - 0.01, -M_PI + 0.01};
  for (double yaw : yaws) {
    const Eigen::Vector3d pose(1.0, -2.0, yaw);
    const double range = 2.5, bearing = -0.7;
    const Eigen::Vector2d landmark(1.0 + range * std::cos(yaw + bearing), -2.0 + range * std::sin(yaw + bearing));
    const Eigen::VectorXd r = Evaluate(range, bearing, Eigen::Matrix2d::Identity(), pose, landmark);
    EXPECT_NEAR(r(0), 0.0, 1e-12);
    EXPECT_NEAR(r(1), 0.0, 1e-12);
  }
}

TEST(RangeBearingResidualTest, GivesTheHandComputedValueAfterAQuarterTurn) {
  // Pose at the origin facing +y, landmark at (1, 0): range 1, bearing -90°. Measured range 2
  // and bearing 0 → e = (-1, -pi/2).
  const Eigen::VectorXd r = Evaluate(2.0, 0.0, Eigen::Matrix2d::Identity(), {0.0, 0.0, M_PI / 2}, {1.0, 0.0});
  EXPECT_NEAR(r(0), -1.0, 1e-12);
  EXPECT_NEAR(r(1), -M_PI / 2, 1e-12);
  // Information diag(4, 9): e scaled by (2, 3).
  const Eigen::VectorXd w =
      Evaluate(2.0, 0.0, Eigen::Vector2d(4.0, 9.0).asDiagonal(), {0.0, 0.0, M_PI / 2}, {1.0, 0.0});
  EXPECT_NEAR(w(0), -2.0, 1e-12);
  EXPECT_NEAR(w(1), -3.0 * M_PI / 2, 1e-12);
}

TEST(RangeBearingResidualTest, WrapsTheBearingErrorAcrossPi) {
  // Landmark at bearing 179° from a pose facing +x, measured at -179°:
  // 179° - (-179°) = 358° ≡ -2°, a 2° error, not 358°.
  const Eigen::Vector2d landmark(std::cos(DegToRad(179.0)), std::sin(DegToRad(179.0)));
  const Eigen::VectorXd r = Evaluate(1.0, DegToRad(-179.0), Eigen::Matrix2d::Identity(), {0.0, 0.0, 0.0}, landmark);
  EXPECT_NEAR(r(0), 0.0, 1e-12);
  EXPECT_NEAR(r(1), DegToRad(-2.0), 1e-12);
}

TEST(RangeBearingResidualTest, WhitensSoThatTheSquaredNormIsTheMahalanobisDistance) {
  Eigen::Matrix2d information;
  information << 5.0, -1.5, -1.5, 2.0;
  // Pose at the origin facing +x, landmark at (3, 4): range 5, bearing atan2(4, 3).
  const double range = 4.2, bearing = 0.5;
  const Eigen::Vector2d e(5.0 - range, std::atan2(4.0, 3.0) - bearing);
  const double mahalanobis = e.dot(information * e);
  const Eigen::VectorXd r = Evaluate(range, bearing, information, {0.0, 0.0, 0.0}, {3.0, 4.0});
  EXPECT_NEAR(r.squaredNorm(), mahalanobis, 1e-9);
  const Eigen::Matrix2d lower = information.llt().matrixL();
  EXPECT_GT(std::abs((lower * e).squaredNorm() - mahalanobis), 0.1);  // matrixL would fail
}

TEST(RangeBearingResidualTest, JacobiansMatchCentralNumericDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> position(-5.0, 5.0), yaw(-M_PI, M_PI), near_pi(-0.05, 0.05), noise(-0.1, 0.1);
  Eigen::Matrix2d information;
  information << 10.0, 3.0, 3.0, 4.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d pose(position(rng), position(rng), i < 4 ? yaw(rng) : M_PI + near_pi(rng));
    const Eigen::Vector2d landmark(position(rng), position(rng));
    const Eigen::Vector2d d = landmark - pose.head<2>();
    const double range = d.norm() + noise(rng);
    const double bearing = std::atan2(d.y(), d.x()) - pose(2) + noise(rng);
    std::unique_ptr<ceres::CostFunction> autodiff(RangeBearingResidual::Create(range, bearing, information));
    const ceres::NumericDiffCostFunction<RangeBearingResidual, ceres::CENTRAL, 2, 3, 2> numeric(
        new RangeBearingResidual(range, bearing, information));
    testing::ExpectSameJacobians(*autodiff, numeric, {pose.data(), landmark.data()}, 1e-6);
  }
}

}  // namespace
}  // namespace contextslam::backend
