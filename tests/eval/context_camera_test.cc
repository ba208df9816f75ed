#include "eval/context_camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

using frontend::Pose2;

ContextSettings Settings(double sigma_r, double sigma_theta) {
  ContextSettings s;  // max_range 3 m, max_bearing 1.0 rad
  s.sigma_r_m = sigma_r;
  s.sigma_theta_rad = sigma_theta;
  return s;
}

// Counts, over 'frames' noisy frames, how often 'text' is reported.
int TimesSeen(const ContextCamera& camera, const Pose2& pose, const std::string& text, int frames) {
  std::mt19937_64 rng(42);
  const WallBitmap walls = testing::TinyWalls();
  int seen = 0;
  for (int i = 0; i < frames; ++i) {
    for (const auto& o : camera.Observe(walls, pose, 0.0, rng)) seen += o.text == text ? 1 : 0;
  }
  return seen;
}

TEST(ContextCameraTest, NeverSeesALandmarkBehindAWall) {
  // The inner wall (x 5.0-5.2, y < 4) stands between the robot at (4, 1) and (5.8, 1).
  const ContextCamera camera({{"BEHIND", {5.8, 1.0, 2.0}}, {"FRONT", {4.8, 1.0, 2.0}}}, Settings(0.05, 0.05));
  const Pose2 pose(4.0, 1.0, 0.0);
  EXPECT_EQ(TimesSeen(camera, pose, "BEHIND", 500), 0);
  EXPECT_EQ(TimesSeen(camera, pose, "FRONT", 500), 500);
}

TEST(ContextCameraTest, NeverSeesALandmarkOutsideRangeOrBearing) {
  const Pose2 pose(1.0, 4.5, 0.0);
  auto at = [&](double range, double bearing) {
    return Eigen::Vector3d(1.0 + range * std::cos(bearing), 4.5 + range * std::sin(bearing), 1.5);
  };
  const ContextCamera camera({{"FAR", at(3.05, 0.0)},
                              {"NEAR", at(2.95, 0.0)},
                              {"RIGHT_OUT", at(1.0, -1.05)},
                              {"RIGHT_IN", at(1.0, -0.95)},
                              {"LEFT_OUT", at(1.0, 1.05)},
                              {"BEHIND_ROBOT", at(1.0, M_PI)}},
                             Settings(0.05, 0.05));
  EXPECT_EQ(TimesSeen(camera, pose, "FAR", 500), 0);
  EXPECT_EQ(TimesSeen(camera, pose, "RIGHT_OUT", 500), 0);
  EXPECT_EQ(TimesSeen(camera, pose, "LEFT_OUT", 500), 0);
  EXPECT_EQ(TimesSeen(camera, pose, "BEHIND_ROBOT", 500), 0);
  EXPECT_EQ(TimesSeen(camera, pose, "NEAR", 500), 500);
  EXPECT_EQ(TimesSeen(camera, pose, "RIGHT_IN", 500), 500);
}

// A landmark 2 m straight ahead, n frames. The measured range and bearing (from the robot-frame
// position) must have mean 2 m and 0 rad and variances sigma_r² and sigma_theta². The sample
// mean has standard error sigma/sqrt(n); the sample variance of Gaussian data has standard
// error sigma²·sqrt(2/(n-1)); the test allows 5 standard errors (a false alarm about once in
// 1.7 million runs per check).
TEST(ContextCameraTest, RangeAndBearingNoiseHaveTheConfiguredVariance) {
  const double sigma_r = 0.02, sigma_theta = 0.03;
  const ContextCamera camera({{"TEA", {3.0, 4.5, 2.7}}}, Settings(sigma_r, sigma_theta));
  const Pose2 pose(1.0, 4.5, 0.0);
  const WallBitmap walls = testing::TinyWalls();
  std::mt19937_64 rng(9);
  const int n = 20000;
  double sum_r = 0, sum_r2 = 0, sum_t = 0, sum_t2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto observations = camera.Observe(walls, pose, 1.5, rng);
    ASSERT_EQ(observations.size(), 1u);
    const auto& o = observations[0];
    EXPECT_EQ(o.text, "TEA");
    EXPECT_DOUBLE_EQ(o.position_m.z(), 2.7);
    EXPECT_DOUBLE_EQ(o.timestamp_s, 1.5);
    const double r = std::hypot(o.position_m.x(), o.position_m.y()) - 2.0;
    const double t = std::atan2(o.position_m.y(), o.position_m.x());
    sum_r += r;
    sum_r2 += r * r;
    sum_t += t;
    sum_t2 += t * t;
  }
  const double mean_r = sum_r / n, mean_t = sum_t / n;
  const double var_r = (sum_r2 - n * mean_r * mean_r) / (n - 1);
  const double var_t = (sum_t2 - n * mean_t * mean_t) / (n - 1);
  EXPECT_NEAR(mean_r, 0.0, 5.0 * sigma_r / std::sqrt(n));
  EXPECT_NEAR(mean_t, 0.0, 5.0 * sigma_theta / std::sqrt(n));
  EXPECT_NEAR(var_r, sigma_r * sigma_r, 5.0 * sigma_r * sigma_r * std::sqrt(2.0 / (n - 1)));
  EXPECT_NEAR(var_t, sigma_theta * sigma_theta, 5.0 * sigma_theta * sigma_theta * std::sqrt(2.0 / (n - 1)));
}

TEST(ContextCameraTest, ReportsTheLandmarkInTheRobotFrame) {
  // Robot at (1, 4.5) heading +90°: a landmark at (2, 5.5) is 1 m ahead (x) and 1 m to the
  // right (y = -1).
  const ContextCamera camera({{"JAM", {2.0, 5.5, 1.0}}}, Settings(0.0, 0.0));
  std::mt19937_64 rng(1);
  const auto o = camera.Observe(testing::TinyWalls(), Pose2(1.0, 4.5, M_PI / 2), 0.0, rng);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(o[0].position_m.y(), -1.0, 1e-12);
}

TEST(ContextCameraTest, MisreadsChangeExactlyOneCharacter) {
  ContextSettings settings = Settings(0.0, 0.0);
  settings.misread_rate = 1.0;
  const ContextCamera camera({{"CEREAL", {3.0, 4.5, 2.0}}}, settings);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    const auto o = camera.Observe(testing::TinyWalls(), Pose2(1.0, 4.5, 0.0), 0.0, rng);
    ASSERT_EQ(o.size(), 1u);
    ASSERT_EQ(o[0].text.size(), 6u);
    int differences = 0;
    for (std::size_t k = 0; k < 6; ++k) differences += o[0].text[k] != std::string("CEREAL")[k] ? 1 : 0;
    EXPECT_EQ(differences, 1) << o[0].text;
  }
}

TEST(ContextCameraTest, FalseDetectionsLieInTheView) {
  ContextSettings settings = Settings(0.0, 0.0);
  settings.false_rate = 1.0;
  const ContextCamera camera({}, settings);
  std::mt19937_64 rng(3);
  // Facing the inner wall from 1 m away: false detections are pulled in to the wall.
  const Pose2 pose(4.0, 1.0, 0.0);
  for (int i = 0; i < 200; ++i) {
    const auto o = camera.Observe(testing::TinyWalls(), pose, 0.0, rng);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0].text.size(), 6u);
    const double range = std::hypot(o[0].position_m.x(), o[0].position_m.y());
    const double bearing = std::atan2(o[0].position_m.y(), o[0].position_m.x());
    EXPECT_LE(range, 3.0 + 1e-9);
    EXPECT_LE(std::abs(bearing), 1.0 + 1e-9);
    // Not beyond the wall face x = 5, i.e. 1 m ahead in the robot frame.
    EXPECT_LE(o[0].position_m.x(), 1.0 + 1e-9);
  }
}

}  // namespace
}  // namespace contextslam::eval
