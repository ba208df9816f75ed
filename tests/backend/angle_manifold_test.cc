// The yaw manifold and the pose manifold built on it.
#include "backend/residuals/angle_manifold.h"

#include <cmath>
#include <memory>

#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

#include "backend/residuals/normalize_angle.h"

namespace contextslam::backend {
namespace {

double DegToRad(double deg) { return deg * M_PI / 180.0; }

TEST(NormalizeAngleTest, WrapsToTheHalfOpenIntervalMinusPiToPi) {
  EXPECT_DOUBLE_EQ(NormalizeAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(NormalizeAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(NormalizeAngle(3.0 * M_PI), M_PI);
  EXPECT_NEAR(NormalizeAngle(DegToRad(358.0)), DegToRad(-2.0), 1e-12);
  EXPECT_NEAR(NormalizeAngle(DegToRad(-358.0)), DegToRad(2.0), 1e-12);
  EXPECT_NEAR(NormalizeAngle(DegToRad(725.0)), DegToRad(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(NormalizeAngle(0.25), 0.25);
}

TEST(AngleManifoldTest, PlusAndMinusWrapAcrossPi) {
  std::unique_ptr<ceres::Manifold> manifold(AngleManifold::Create());
  const double x = DegToRad(179.0), delta = DegToRad(2.0);
  double x_plus_delta = 0.0;
  ASSERT_TRUE(manifold->Plus(&x, &delta, &x_plus_delta));
  EXPECT_NEAR(x_plus_delta, DegToRad(-179.0), 1e-12);
  double y_minus_x = 0.0;
  ASSERT_TRUE(manifold->Minus(&x_plus_delta, &x, &y_minus_x));
  EXPECT_NEAR(y_minus_x, DegToRad(2.0), 1e-12);
  double jacobian = 0.0;
  ASSERT_TRUE(manifold->PlusJacobian(&x, &jacobian));
  EXPECT_DOUBLE_EQ(jacobian, 1.0);
}

}  // namespace
}  // namespace contextslam::backend

// EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD names Ceres' matchers and Vector unqualified.
namespace ceres {
namespace {

TEST(AngleManifoldTest, InvariantsHoldNearPlusPi) {
  std::unique_ptr<Manifold> manifold_ptr(contextslam::backend::AngleManifold::Create());
  const Manifold& manifold = *manifold_ptr;
  Vector x(1), delta(1), y(1);
  x << M_PI - 0.01;
  delta << 0.3;  // x + delta crosses +pi
  y << -M_PI + 0.02;
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-9);
}

TEST(PoseManifoldTest, InvariantsHoldNearPlusPi) {
  std::unique_ptr<Manifold> manifold_ptr(contextslam::backend::PoseManifold::Create());
  const Manifold& manifold = *manifold_ptr;
  Vector x(3), delta(3), y(3);
  x << 1.0, -2.0, M_PI - 0.01;
  delta << 0.5, 0.25, 0.3;
  y << -3.0, 0.5, -M_PI + 0.02;
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-9);
}

}  // namespace
}  // namespace ceres
