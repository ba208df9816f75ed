#include "eval/lidar_simulator.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

// The inner wall's left face is the line x = 5.0 (cells 100..103, 0.05 m each), for y < 4.
TEST(CastRayOnWallsTest, HitsAnAxisAlignedWallAtTheAnalyticDistance) {
  const WallBitmap walls = testing::TinyWalls();
  const Eigen::Vector2d origin(2.0, 1.0);
  // Straight at the wall: 5.0 - 2.0 = 3.0 m.
  EXPECT_NEAR(CastRayOnWalls(walls, origin, 0.0, 10.0), 3.0, 1e-9);
  // At an angle a the ray meets x = 5 after 3 / cos(a) metres, at y = 1 + 3 tan(a), which
  // for these angles lies between the bottom border (0.2) and the wall top (4).
  for (const double a : {0.1, -0.2, 0.5, 0.7}) {
    EXPECT_NEAR(CastRayOnWalls(walls, origin, a, 10.0), 3.0 / std::cos(a), 1e-9) << a;
  }
  // Down to the bottom border, whose top face is y = 0.2: 0.8 m.
  EXPECT_NEAR(CastRayOnWalls(walls, origin, -M_PI / 2, 10.0), 0.8, 1e-9);
  // Left to the border face x = 0.2 from x = 2: 1.8 m.
  EXPECT_NEAR(CastRayOnWalls(walls, origin, M_PI, 10.0), 1.8, 1e-9);
}

TEST(CastRayOnWallsTest, ReportsNoHitBeyondMaxRangeAndZeroInsideAWall) {
  const WallBitmap walls = testing::TinyWalls();
  EXPECT_EQ(CastRayOnWalls(walls, {2.0, 1.0}, 0.0, 2.99), kNoHit);
  EXPECT_EQ(CastRayOnWalls(walls, {5.1, 1.0}, 0.0, 10.0), 0.0);
  // Above the inner wall (y = 5 > 4) the ray runs on to the right border face x = 9.8.
  EXPECT_NEAR(CastRayOnWalls(walls, {2.0, 5.0}, 0.0, 10.0), 7.8, 1e-9);
}

TEST(CastRayOnCircleTest, MatchesTheAnalyticDistance) {
  const Circle leg{{3.0, 0.0}, 0.06};
  // Head-on: centre distance minus radius.
  EXPECT_NEAR(CastRayOnCircle({0.0, 0.0}, {1.0, 0.0}, leg), 3.0 - 0.06, 1e-12);
  // Off-centre by d = 0.03: the chord's near end is at sqrt(9 ... ) = 3 - sqrt(r² - d²).
  const double d = 0.03;
  EXPECT_NEAR(CastRayOnCircle({0.0, d}, {1.0, 0.0}, leg), 3.0 - std::sqrt(0.06 * 0.06 - d * d), 1e-12);
  // Passing just outside the circle and pointing away: no hit.
  EXPECT_EQ(CastRayOnCircle({0.0, 0.07}, {1.0, 0.0}, leg), kNoHit);
  EXPECT_EQ(CastRayOnCircle({0.0, 0.0}, {-1.0, 0.0}, leg), kNoHit);
  // From inside the circle: not seen.
  EXPECT_EQ(CastRayOnCircle({3.0, 0.0}, {1.0, 0.0}, leg), kNoHit);
}

TEST(LidarSimulatorTest, BeamsSeeLegsInFrontOfWalls) {
  LidarSettings settings;
  settings.fov_rad = M_PI;
  settings.beams = 181;  // one beam per degree, beam 90 straight ahead
  settings.max_range_m = 10.0;
  const LidarSimulator lidar(settings);
  EXPECT_NEAR(lidar.AngleMin(), -M_PI / 2, 1e-12);
  EXPECT_NEAR(lidar.AngleIncrement(), M_PI / 180.0, 1e-12);
  const WallBitmap walls = testing::TinyWalls();
  // Robot at (2, 1) facing +y; a leg of radius 0.06 at (2, 2.5), straight ahead.
  const frontend::Pose2 pose(2.0, 1.0, M_PI / 2);
  std::vector<double> ranges;
  lidar.TrueRanges(walls, {{{2.0, 2.5}, 0.06}}, pose, &ranges);
  ASSERT_EQ(ranges.size(), 181u);
  EXPECT_NEAR(ranges[90], 1.5 - 0.06, 1e-12);
  // One degree off, the ray passes the centre at 1.5·sin(1°) = 0.026 m: hits at
  // 1.5·cos(1°) - sqrt(0.06² - 0.026²).
  const double off = 1.5 * std::sin(M_PI / 180), along = 1.5 * std::cos(M_PI / 180);
  EXPECT_NEAR(ranges[91], along - std::sqrt(0.06 * 0.06 - off * off), 1e-9);
  EXPECT_NEAR(ranges[89], along - std::sqrt(0.06 * 0.06 - off * off), 1e-9);
  // Five degrees off (0.13 m) misses the leg: the top border face y = 5.8 at 4.8 / cos(5°).
  EXPECT_NEAR(ranges[95], 4.8 / std::cos(5 * M_PI / 180), 1e-9);
  // Beam 0 is 90° to the right of the heading +y, so it points along +x: the inner wall at
  // x = 5 is 3 m away.
  EXPECT_NEAR(ranges[0], 3.0, 1e-9);
}

TEST(LidarSimulatorTest, TellsWhichLegEachBeamHit) {
  LidarSettings settings;
  settings.fov_rad = M_PI;
  settings.beams = 181;
  const LidarSimulator lidar(settings);
  const WallBitmap walls = testing::TinyWalls();
  const frontend::Pose2 pose(2.0, 1.0, M_PI / 2);
  // Leg 0 straight ahead, leg 1 behind it (hidden), leg 2 ten degrees to the left.
  const std::vector<Circle> legs = {
      {{2.0, 2.5}, 0.06}, {{2.0, 3.5}, 0.06}, {{2.0 - 1.5 * std::sin(0.1745), 1.0 + 1.5 * std::cos(0.1745)}, 0.06}};
  std::vector<double> ranges;
  std::vector<int> hits;
  lidar.TrueRanges(walls, legs, pose, &ranges, &hits);
  ASSERT_EQ(hits.size(), 181u);
  EXPECT_EQ(hits[89], 0);
  EXPECT_EQ(hits[90], 0);
  EXPECT_EQ(hits[91], 0);
  EXPECT_EQ(hits[100], 2);
  EXPECT_EQ(hits[95], kNoLeg);
  EXPECT_EQ(hits[0], kNoLeg);
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 0);  // occluded by leg 0
  // Asking for the labels changes no range and draws no extra noise.
  std::mt19937_64 a(3), b(3);
  const frontend::LaserScan with = lidar.Scan(walls, legs, pose, 0.0, a, &hits);
  const frontend::LaserScan without = lidar.Scan(walls, legs, pose, 0.0, b);
  EXPECT_EQ(with.ranges_m, without.ranges_m);
  EXPECT_EQ(a(), b());
}

TEST(LidarSimulatorTest, WritesNoReturnAboveMaxRange) {
  LidarSettings settings;
  settings.beams = 3;
  settings.fov_rad = 0.2;
  settings.max_range_m = 2.0;
  settings.sigma_m = 0.0;
  const LidarSimulator lidar(settings);
  std::mt19937_64 rng(1);
  // From (2, 5) facing +x the right border is 7.8 m away: beyond 2 m, so no return.
  const frontend::LaserScan scan = lidar.Scan(testing::TinyWalls(), {}, frontend::Pose2(2.0, 5.0, 0.0), 0.0, rng);
  ASSERT_EQ(scan.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(scan.ranges_m[i], 3.0f);
    EXPECT_TRUE(scan.IsNoReturn(i));
  }
  EXPECT_DOUBLE_EQ(scan.range_max_m, 2.0);
}

// Range noise: n draws at a wall 3 m away. The sample mean has standard error sigma/sqrt(n), and
// for Gaussian data the sample variance has standard error sigma²·sqrt(2/(n-1)); we allow 5
// standard errors (a false alarm about once in 1.7 million runs).
TEST(LidarSimulatorTest, RangeNoiseHasTheConfiguredMeanAndVariance) {
  LidarSettings settings;
  settings.beams = 1;
  settings.sigma_m = 0.02;
  const LidarSimulator lidar(settings);
  std::mt19937_64 rng(7);
  const WallBitmap walls = testing::TinyWalls();
  const int n = 20000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = lidar.Scan(walls, {}, frontend::Pose2(2.0, 1.0, 0.0), 0.0, rng).ranges_m[0] - 3.0;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n;
  const double variance = (sum_sq - n * mean * mean) / (n - 1);
  const double sigma2 = 0.02 * 0.02;
  // Ranges are rounded to 1 mm: that adds a variance of 0.001²/12 ≈ 8e-8 m², far below the
  // variance bound 5·sigma²·sqrt(2/(n-1)) ≈ 1.4e-5 m².
  EXPECT_NEAR(mean, 0.0, 5.0 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(variance, sigma2, 5.0 * sigma2 * std::sqrt(2.0 / (n - 1)));
}

}  // namespace
}  // namespace contextslam::eval
