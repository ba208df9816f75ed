#include "mapping/scan_degeneracy.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace contextslam::mapping {
namespace {

constexpr double kPi = 3.14159265358979323846;

// End points of beams 1° apart from the origin onto the walls y = ±1 of a corridor along x,
// in beam order (right wall, then left wall).
std::vector<Eigen::Vector2d> Corridor() {
  std::vector<Eigen::Vector2d> points;
  for (int deg = -150; deg <= -30; ++deg) {
    const double a = deg * kPi / 180.0;
    points.emplace_back(-std::cos(a) / std::sin(a), -1.0);
  }
  for (int deg = 30; deg <= 150; ++deg) {
    const double a = deg * kPi / 180.0;
    points.emplace_back(std::cos(a) / std::sin(a), 1.0);
  }
  return points;
}

TEST(SurfaceNormalSpreadTest, ACorridorsWallsFaceAcrossItOnly) {
  const Eigen::Matrix2d spread = SurfaceNormalSpread(Corridor());
  EXPECT_NEAR(spread(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(spread(1, 1), 1.0, 1e-9);
  EXPECT_NEAR(spread(0, 1), 0.0, 1e-9);
}

TEST(SurfaceNormalSpreadTest, ARoundRoomsWallsFaceEveryWay) {
  std::vector<Eigen::Vector2d> circle;
  for (int deg = 0; deg < 360; ++deg) circle.emplace_back(std::cos(deg * kPi / 180.0), std::sin(deg * kPi / 180.0));
  const Eigen::Matrix2d spread = SurfaceNormalSpread(circle);
  // The first and last points have one neighbour only: of 358 normals, those facing x add up to
  // Σ cos² = 180 - 2 (the two missing face x), so 178 / 358 = 0.4972.
  EXPECT_NEAR(spread(0, 0), 0.5, 0.005);
  EXPECT_NEAR(spread(1, 1), 0.5, 0.005);
  EXPECT_NEAR(spread(0, 1), 0.0, 1e-3);
  EXPECT_LT(spread(0, 0), 0.5);
}

TEST(SurfaceNormalSpreadTest, NoNormalIsTakenAcrossAGapAndTooFewMeanNothingKnown) {
  // Two points per wall 0.1 m apart, the walls 2 m apart: every point has a neighbour across the
  // gap, so there is no normal at all.
  const std::vector<Eigen::Vector2d> sparse = {{0.0, -1.0}, {0.1, -1.0}, {0.0, 1.0}, {0.1, 1.0}};
  EXPECT_TRUE(SurfaceNormalSpread(sparse).isApprox(0.5 * Eigen::Matrix2d::Identity()));
  EXPECT_TRUE(SurfaceNormalSpread({}).isApprox(0.5 * Eigen::Matrix2d::Identity()));
}

TEST(MatchInformationShareTest, KeepsTheFloorAlongACorridorAndAllOfItInARoom) {
  const Eigen::Matrix2d corridor = MatchInformationShare(Eigen::Vector2d(0.0, 1.0).asDiagonal(), 0.3);
  EXPECT_NEAR(corridor(0, 0), 0.3, 1e-12);
  EXPECT_NEAR(corridor(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(corridor(0, 1), 0.0, 1e-12);
  EXPECT_TRUE(MatchInformationShare(0.5 * Eigen::Matrix2d::Identity(), 0.3).isApprox(Eigen::Matrix2d::Identity()));
  // Between the two: twice the eigenvalue.
  const Eigen::Matrix2d between = MatchInformationShare(Eigen::Vector2d(0.4, 0.6).asDiagonal(), 0.3);
  EXPECT_NEAR(between(0, 0), 0.8, 1e-12);
  EXPECT_NEAR(between(1, 1), 1.0, 1e-12);
  // A corridor along the diagonal: the share follows its direction.
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(kPi / 4).toRotationMatrix();
  const Eigen::Matrix2d diagonal =
      MatchInformationShare(r * Eigen::Vector2d(0.0, 1.0).asDiagonal() * r.transpose(), 0.3);
  const Eigen::Vector2d along = r.col(0), across = r.col(1);
  EXPECT_NEAR(along.dot(diagonal * along), 0.3, 1e-12);
  EXPECT_NEAR(across.dot(diagonal * across), 1.0, 1e-12);
  // A floor of 1 leaves everything whole.
  EXPECT_TRUE(MatchInformationShare(Eigen::Vector2d(0.0, 1.0).asDiagonal(), 1.0).isApprox(Eigen::Matrix2d::Identity()));
}

}  // namespace
}  // namespace contextslam::mapping
