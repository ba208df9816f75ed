// The SE(2) relative-pose residual: values worked by hand, whitening, Jacobians.
#include "backend/residuals/relative_pose_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "backend/residuals/angle_manifold.h"
#include "frontend/pose2.h"
#include "tests/backend/residual_test_helpers.h"

namespace contextslam::backend {
namespace {

using testing::DegToRad;
using testing::Residuals;

Eigen::Vector3d ToVector(const frontend::Pose2& p) { return {p.x_m, p.y_m, p.theta_rad}; }

Eigen::VectorXd Evaluate(const Eigen::Vector3d& z, const Eigen::Matrix3d& information, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  std::unique_ptr<ceres::CostFunction> cost(RelativePoseResidual::Create(z, information));
  return Residuals(*cost, {a.data(), b.data()});
}

TEST(RelativePoseResidualTest, IsZeroAtTheTrueConfiguration) {
  // b = a ⊕ z with frontend::Pose2 composition, including headings around ±pi.
  const std::vector<std::pair<frontend::Pose2, frontend::Pose2>> cases = {
      {{1.0, 2.0, 0.3}, {0.5, -0.2, 0.4}},
      {{-3.0, 0.5, M_PI - 0.01}, {1.0, 0.1, 0.05}},
      {{0.0, 0.0, -M_PI + 0.01}, {-0.7, 2.0, -0.05}},
  };
  for (const auto& [a, z] : cases) {
    const Eigen::VectorXd r = Evaluate(ToVector(z), Eigen::Matrix3d::Identity(), ToVector(a), ToVector(a.Compose(z)));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r(i), 0.0, 1e-12) << "residual " << i;
  }
}

TEST(RelativePoseResidualTest, GivesTheHandComputedValueAfterQuarterTurns) {
  // a at (1, 0) facing +y; b 2 m further along +y, turned to face -x. In a's frame b is at
  // (2, 0) with heading +90°; measured (1, 0, 0) → e = (1, 0, pi/2).
  const Eigen::VectorXd r1 =
      Evaluate({1.0, 0.0, 0.0}, Eigen::Matrix3d::Identity(), {1.0, 0.0, M_PI / 2}, {1.0, 2.0, M_PI});
  EXPECT_NEAR(r1(0), 1.0, 1e-12);
  EXPECT_NEAR(r1(1), 0.0, 1e-12);
  EXPECT_NEAR(r1(2), M_PI / 2, 1e-12);
  // a at the origin facing +y; b at (-1, 0) is 1 m to a's left: (0, 1) in a's frame.
  const Eigen::VectorXd r2 =
      Evaluate({0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity(), {0.0, 0.0, M_PI / 2}, {-1.0, 0.0, M_PI / 2});
  EXPECT_NEAR(r2(0), 0.0, 1e-12);
  EXPECT_NEAR(r2(1), 1.0, 1e-12);
  EXPECT_NEAR(r2(2), 0.0, 1e-12);
  // Information diag(4, 9, 1) scales each residual by its square root: (2, 3, pi/2).
  const Eigen::VectorXd r3 =
      Evaluate({1.0, -1.0, 0.0}, Eigen::Vector3d(4.0, 9.0, 1.0).asDiagonal(), {0.0, 0.0, 0.0}, {2.0, 0.0, M_PI / 2});
  EXPECT_NEAR(r3(0), 2.0, 1e-12);
  EXPECT_NEAR(r3(1), 3.0, 1e-12);
  EXPECT_NEAR(r3(2), M_PI / 2, 1e-12);
}

TEST(RelativePoseResidualTest, WrapsTheYawErrorAcrossPi) {
  // 179° against -179° with a zero measurement: the yaw error is +2°, not -358°.
  const Eigen::VectorXd r =
      Evaluate({0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity(), {0.0, 0.0, DegToRad(179.0)}, {0.0, 0.0, DegToRad(-179.0)});
  EXPECT_NEAR(r(2), DegToRad(2.0), 1e-12);
  // The other way round, measured +170°: 179° - (-179°) - 170° = 188° ≡ -172°.
  const Eigen::VectorXd r2 = Evaluate({0.0, 0.0, DegToRad(170.0)}, Eigen::Matrix3d::Identity(),
                                      {0.0, 0.0, DegToRad(-179.0)}, {0.0, 0.0, DegToRad(179.0)});
  EXPECT_NEAR(r2(2), DegToRad(-172.0), 1e-12);
}

TEST(RelativePoseResidualTest, WhitensSoThatTheSquaredNormIsTheMahalanobisDistance) {
  Eigen::Matrix3d information;
  information << 4.0, 1.0, 0.5,  //
      1.0, 3.0, -0.7,            //
      0.5, -0.7, 2.0;
  const frontend::Pose2 a(0.3, -1.2, 2.5), b(1.1, 0.4, -2.9);
  const Eigen::Vector3d z(0.2, 1.5, 0.9);
  // e by hand from frontend::Pose2: a⁻¹ ⊕ b minus z, the yaw wrapped.
  const frontend::Pose2 a_b = a.Between(b);
  const Eigen::Vector3d e(a_b.x_m - z(0), a_b.y_m - z(1), frontend::NormalizeAngle(a_b.theta_rad - z(2)));
  const double mahalanobis = e.dot(information * e);

  const Eigen::VectorXd r = Evaluate(z, information, ToVector(a), ToVector(b));
  EXPECT_NEAR(r.squaredNorm(), mahalanobis, 1e-9);
  // The lower factor L (Ω = L Lᵀ) gives eᵀ Lᵀ L e, which differs here by far more than the
  // tolerance above, so the check catches matrixL() in place of matrixU().
  const Eigen::Matrix3d lower = information.llt().matrixL();
  EXPECT_GT(std::abs((lower * e).squaredNorm() - mahalanobis), 0.1);
}

// Random poses with headings drawn near ±pi as well as anywhere, and a measurement close to
// the true relative pose (so the yaw error stays away from its own wrap point).
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> RandomPairs(std::mt19937* rng) {
  std::uniform_real_distribution<double> position(-5.0, 5.0), yaw(-M_PI, M_PI), near_pi(-0.05, 0.05);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  for (int i = 0; i < 8; ++i) {
    const double yaw_a = i < 4 ? yaw(*rng) : frontend::NormalizeAngle(M_PI + near_pi(*rng));
    const double yaw_b = i < 4 ? yaw(*rng) : frontend::NormalizeAngle(M_PI + near_pi(*rng));
    pairs.push_back({{position(*rng), position(*rng), yaw_a}, {position(*rng), position(*rng), yaw_b}});
  }
  return pairs;
}

TEST(RelativePoseResidualTest, JacobiansMatchCentralNumericDifferences) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::Matrix3d information;
  information << 10.0, 2.0, 1.0, 2.0, 5.0, -1.0, 1.0, -1.0, 20.0;
  for (const auto& [a, b] : RandomPairs(&rng)) {
    const frontend::Pose2 a_b = frontend::Pose2(a(0), a(1), a(2)).Between({b(0), b(1), b(2)});
    const Eigen::Vector3d z(a_b.x_m + noise(rng), a_b.y_m + noise(rng), a_b.theta_rad + noise(rng));
    std::unique_ptr<ceres::CostFunction> autodiff(RelativePoseResidual::Create(z, information));
    const ceres::NumericDiffCostFunction<RelativePoseResidual, ceres::CENTRAL, 3, 3, 3> numeric(
        new RelativePoseResidual(z, information));
    testing::ExpectSameJacobians(*autodiff, numeric, {a.data(), b.data()}, 1e-6);
  }
}

TEST(RelativePoseResidualTest, PassesTheGradientCheckerWithAndWithoutTheManifold) {
  std::mt19937 rng(7);
  std::unique_ptr<ceres::Manifold> pose_manifold(PoseManifold::Create());
  const std::vector<const ceres::Manifold*> manifolds = {pose_manifold.get(), pose_manifold.get()};
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  for (const auto& [a, b] : RandomPairs(&rng)) {
    const frontend::Pose2 a_b = frontend::Pose2(a(0), a(1), a(2)).Between({b(0), b(1), b(2)});
    std::unique_ptr<ceres::CostFunction> cost(
        RelativePoseResidual::Create({a_b.x_m + 0.1, a_b.y_m - 0.2, a_b.theta_rad + 0.3}, Eigen::Matrix3d::Identity()));
    const std::vector<const double*> parameters = {a.data(), b.data()};
    ceres::GradientChecker::ProbeResults results;
    ceres::GradientChecker plain(cost.get(), no_manifolds, ceres::NumericDiffOptions());
    EXPECT_TRUE(plain.Probe(parameters.data(), 1e-6, &results)) << results.error_log;
    ceres::GradientChecker on_manifold(cost.get(), &manifolds, ceres::NumericDiffOptions());
    EXPECT_TRUE(on_manifold.Probe(parameters.data(), 1e-6, &results)) << results.error_log;
  }
}

}  // namespace
}  // namespace contextslam::backend
