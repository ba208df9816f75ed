// The prior on one pose.
#include "backend/residuals/pose_prior_residual.h"

#include <cmath>
#include <memory>
#include <random>

#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "tests/backend/residual_test_helpers.h"

namespace contextslam::backend {
namespace {

using testing::DegToRad;

Eigen::VectorXd Evaluate(const Eigen::Vector3d& prior, const Eigen::Matrix3d& information,
                         const Eigen::Vector3d& pose) {
  std::unique_ptr<ceres::CostFunction> cost(PosePriorResidual::Create(prior, information));
  return testing::Residuals(*cost, {pose.data()});
}

TEST(PosePriorResidualTest, IsZeroAtThePrior) {
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1.0, -2.0, 0.3), Eigen::Vector3d(0.0, 4.0, M_PI), Eigen::Vector3d(-1.0, 0.5, -M_PI + 1e-3)}) {
    const Eigen::VectorXd r = Evaluate(p, Eigen::Matrix3d::Identity(), p);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r(i), 0.0, 1e-12);
  }
}

TEST(PosePriorResidualTest, GivesTheHandComputedValue) {
  // One metre along +x and +y and a quarter turn from a prior at the origin; information
  // diag(4, 1, 9) → (2, 1, 3 pi/2).
  const Eigen::VectorXd r =
      Evaluate({0.0, 0.0, 0.0}, Eigen::Vector3d(4.0, 1.0, 9.0).asDiagonal(), {1.0, 1.0, M_PI / 2});
  EXPECT_NEAR(r(0), 2.0, 1e-12);
  EXPECT_NEAR(r(1), 1.0, 1e-12);
  EXPECT_NEAR(r(2), 3.0 * M_PI / 2, 1e-12);
}

TEST(PosePriorResidualTest, WrapsTheYawErrorAcrossPi) {
  const Eigen::VectorXd r =
      Evaluate({0.0, 0.0, DegToRad(179.0)}, Eigen::Matrix3d::Identity(), {0.0, 0.0, DegToRad(-179.0)});
  EXPECT_NEAR(r(2), DegToRad(2.0), 1e-12);
}

TEST(PosePriorResidualTest, WhitensSoThatTheSquaredNormIsTheMahalanobisDistance) {
  Eigen::Matrix3d information;
  information << 4.0, 1.0, 0.5, 1.0, 3.0, -0.7, 0.5, -0.7, 2.0;
  const Eigen::Vector3d e(1.0, -1.0, 0.5);
  const double mahalanobis = e.dot(information * e);
  const Eigen::VectorXd r = Evaluate({1.0, 2.0, 0.5}, information, Eigen::Vector3d(1.0, 2.0, 0.5) + e);
  EXPECT_NEAR(r.squaredNorm(), mahalanobis, 1e-9);
  const Eigen::Matrix3d lower = information.llt().matrixL();
  EXPECT_GT(std::abs((lower * e).squaredNorm() - mahalanobis), 0.1);  // matrixL would fail
}

TEST(PosePriorResidualTest, JacobiansMatchCentralNumericDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> position(-5.0, 5.0), yaw(-M_PI, M_PI), small(-0.3, 0.3);
  Eigen::Matrix3d information;
  information << 10.0, 2.0, 1.0, 2.0, 5.0, -1.0, 1.0, -1.0, 20.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d pose(position(rng), position(rng), i < 4 ? yaw(rng) : M_PI - 0.01 * i);
    const Eigen::Vector3d prior(pose(0) + small(rng), pose(1) + small(rng), pose(2) + small(rng));
    std::unique_ptr<ceres::CostFunction> autodiff(PosePriorResidual::Create(prior, information));
    const ceres::NumericDiffCostFunction<PosePriorResidual, ceres::CENTRAL, 3, 3> numeric(
        new PosePriorResidual(prior, information));
    testing::ExpectSameJacobians(*autodiff, numeric, {pose.data()}, 1e-6);
  }
}

}  // namespace
}  // namespace contextslam::backend
