// The landmark-as-a-point-in-the-pose-frame residual (g2o's EDGE_SE2_XY).
#include "backend/residuals/point_in_pose_residual.h"

#include <cmath>
#include <memory>
#include <random>

#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "frontend/pose2.h"
#include "tests/backend/residual_test_helpers.h"

namespace contextslam::backend {
namespace {

Eigen::VectorXd Evaluate(const Eigen::Vector2d& z, const Eigen::Matrix2d& information, const Eigen::Vector3d& pose,
                         const Eigen::Vector2d& landmark) {
  std::unique_ptr<ceres::CostFunction> cost(PointInPoseResidual::Create(z, information));
  return testing::Residuals(*cost, {pose.data(), landmark.data()});
}

TEST(PointInPoseResidualTest, IsZeroAtTheTrueConfiguration) {
  // l = pose ⊕ z with frontend::Pose2::TransformPoint.
  for (double yaw : {0.3, M_PI - 0.01, -M_PI + 0.01}) {
    const frontend::Pose2 pose(1.0, -2.0, yaw);
    const Eigen::Vector2d z(2.0, -0.5);
    const Eigen::Vector2d l = pose.TransformPoint(z);
    const Eigen::VectorXd r = Evaluate(z, Eigen::Matrix2d::Identity(), {pose.x_m, pose.y_m, pose.theta_rad}, l);
    EXPECT_NEAR(r(0), 0.0, 1e-12);
    EXPECT_NEAR(r(1), 0.0, 1e-12);
  }
}

TEST(PointInPoseResidualTest, GivesTheHandComputedValueAfterAQuarterTurn) {
  // Pose at (1, 1) facing +y; landmark at (1, 3) is 2 m straight ahead: (2, 0) in the pose
  // frame. Measured (1, 1) → e = (1, -1); information diag(4, 9) → r = (2, -3).
  const Eigen::VectorXd r =
      Evaluate({1.0, 1.0}, Eigen::Vector2d(4.0, 9.0).asDiagonal(), {1.0, 1.0, M_PI / 2}, {1.0, 3.0});
  EXPECT_NEAR(r(0), 2.0, 1e-12);
  EXPECT_NEAR(r(1), -3.0, 1e-12);
  // Facing -x (yaw pi), a landmark 1 m along +y is on the right: (0, -1).
  const Eigen::VectorXd s = Evaluate({0.0, 0.0}, Eigen::Matrix2d::Identity(), {0.0, 0.0, M_PI}, {0.0, 1.0});
  EXPECT_NEAR(s(0), 0.0, 1e-12);
  EXPECT_NEAR(s(1), -1.0, 1e-12);
}

TEST(PointInPoseResidualTest, WhitensSoThatTheSquaredNormIsTheMahalanobisDistance) {
  Eigen::Matrix2d information;
  information << 5.0, -1.5, -1.5, 2.0;
  // Pose at the origin facing +x: the landmark is its own point in the pose frame.
  const Eigen::Vector2d landmark(3.0, 4.0), z(2.5, 4.6);
  const Eigen::Vector2d e = landmark - z;
  const double mahalanobis = e.dot(information * e);
  const Eigen::VectorXd r = Evaluate(z, information, {0.0, 0.0, 0.0}, landmark);
  EXPECT_NEAR(r.squaredNorm(), mahalanobis, 1e-9);
  const Eigen::Matrix2d lower = information.llt().matrixL();
  EXPECT_GT(std::abs((lower * e).squaredNorm() - mahalanobis), 0.1);  // matrixL would fail
}

TEST(PointInPoseResidualTest, JacobiansMatchCentralNumericDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(-5.0, 5.0), yaw(-M_PI, M_PI), near_pi(-0.05, 0.05);
  Eigen::Matrix2d information;
  information << 10.0, 3.0, 3.0, 4.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d pose(position(rng), position(rng), i < 4 ? yaw(rng) : M_PI + near_pi(rng));
    const Eigen::Vector2d landmark(position(rng), position(rng));
    const Eigen::Vector2d z(position(rng), position(rng));
    std::unique_ptr<ceres::CostFunction> autodiff(PointInPoseResidual::Create(z, information));
    const ceres::NumericDiffCostFunction<PointInPoseResidual, ceres::CENTRAL, 2, 3, 2> numeric(
        new PointInPoseResidual(z, information));
    testing::ExpectSameJacobians(*autodiff, numeric, {pose.data(), landmark.data()}, 1e-6);
  }
}

}  // namespace
}  // namespace contextslam::backend
