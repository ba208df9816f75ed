#include "frontend/pose2.h"

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

constexpr double kTolerance = 1e-12;

void ExpectPoseNear(const Pose2& expected, const Pose2& actual) {
  EXPECT_NEAR(expected.x_m, actual.x_m, kTolerance);
  EXPECT_NEAR(expected.y_m, actual.y_m, kTolerance);
  EXPECT_NEAR(NormalizeAngle(expected.theta_rad - actual.theta_rad), 0.0, kTolerance);
}

TEST(NormalizeAngleTest, WrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, kTolerance);
  EXPECT_NEAR(NormalizeAngle(-3.0 * M_PI / 2.0), M_PI / 2.0, kTolerance);
  EXPECT_NEAR(NormalizeAngle(4.0 * M_PI + 0.1), 0.1, kTolerance);
  // -pi maps to +pi: the interval is (-pi, pi].
  EXPECT_DOUBLE_EQ(NormalizeAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(NormalizeAngle(M_PI), M_PI);
}

TEST(Pose2Test, ComposesByHand) {
  // A robot at (1, 2) facing +y moves 1 m forward and turns left by 90°: it ends at (1, 3)
  // facing -x.
  const Pose2 a(1.0, 2.0, M_PI / 2.0);
  const Pose2 step(1.0, 0.0, M_PI / 2.0);
  ExpectPoseNear(Pose2(1.0, 3.0, M_PI), a.Compose(step));
}

TEST(Pose2Test, InverseUndoesCompose) {
  const Pose2 a(0.3, -1.7, 2.9);
  ExpectPoseNear(Pose2(), a.Compose(a.Inverse()));
  ExpectPoseNear(Pose2(), a.Inverse().Compose(a));
}

TEST(Pose2Test, BetweenIsTheRelativePose) {
  const Pose2 a(2.0, 1.0, 3.0);
  const Pose2 b(-1.0, 4.0, -3.0);
  const Pose2 relative = a.Between(b);
  ExpectPoseNear(b, a.Compose(relative));
  // Across the ±pi cut the relative heading is the short way round.
  EXPECT_NEAR(relative.theta_rad, -6.0 + 2.0 * M_PI, kTolerance);
}

TEST(Pose2Test, TransformsPointsIntoTheParentFrame) {
  const Pose2 a(1.0, 1.0, M_PI / 2.0);
  const Eigen::Vector2d p = a.TransformPoint({2.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, kTolerance);
  EXPECT_NEAR(p.y(), 3.0, kTolerance);
}

TEST(Pose2Test, InterpolatesHeadingAlongTheShortArc) {
  const Pose2 mid = Interpolate(Pose2(0.0, 0.0, M_PI - 0.1), Pose2(2.0, 0.0, -M_PI + 0.1), 0.5);
  EXPECT_NEAR(mid.x_m, 1.0, kTolerance);
  EXPECT_NEAR(std::abs(mid.theta_rad), M_PI, kTolerance);
}

}  // namespace
}  // namespace contextslam::frontend
