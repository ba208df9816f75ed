#include "eval/odometry_noise.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace contextslam::eval {
namespace {

using frontend::Pose2;

TEST(OdometryNoiseTest, DecomposesAndReappliesAMotion) {
  // From (1, 2) heading 0, to (1 + 0.5 cos 0.3, 2 + 0.5 sin 0.3) heading 0.1:
  // rot1 = 0.3, trans = 0.5, rot2 = 0.1 - 0.3 = -0.2.
  const Pose2 from(1.0, 2.0, 0.0);
  const Pose2 to(1.0 + 0.5 * std::cos(0.3), 2.0 + 0.5 * std::sin(0.3), 0.1);
  const OdometryMotion m = DecomposeMotion(from, to);
  EXPECT_NEAR(m.rot1_rad, 0.3, 1e-12);
  EXPECT_NEAR(m.trans_m, 0.5, 1e-12);
  EXPECT_NEAR(m.rot2_rad, -0.2, 1e-12);
  const Pose2 back = ApplyMotion(from, m);
  EXPECT_NEAR(back.x_m, to.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, to.y_m, 1e-12);
  EXPECT_NEAR(back.theta_rad, to.theta_rad, 1e-12);
  // A turn in place has no rot1.
  const OdometryMotion turn = DecomposeMotion(from, Pose2(1.0, 2.0, 0.4));
  EXPECT_DOUBLE_EQ(turn.rot1_rad, 0.0);
  EXPECT_DOUBLE_EQ(turn.trans_m, 0.0);
  EXPECT_NEAR(turn.rot2_rad, 0.4, 1e-12);
}

// Backing up is a negative translation, not a half turn, a drive and a half turn back: its
// noise is that of the same motion forwards, and a robot that reverses keeps its heading.
TEST(OdometryNoiseTest, BackingUpIsANegativeTranslation) {
  const Pose2 from(1.0, 2.0, 0.5);
  const Pose2 to(1.0 - 0.2 * std::cos(0.6), 2.0 - 0.2 * std::sin(0.6), 0.55);  // 0.2 m back, 0.1 rad off the heading
  const OdometryMotion m = DecomposeMotion(from, to);
  EXPECT_NEAR(m.rot1_rad, 0.1, 1e-12);
  EXPECT_NEAR(m.trans_m, -0.2, 1e-12);
  EXPECT_NEAR(m.rot2_rad, -0.05, 1e-12);
  const Pose2 back = ApplyMotion(from, m);
  EXPECT_NEAR(back.x_m, to.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, to.y_m, 1e-12);
  EXPECT_NEAR(back.theta_rad, to.theta_rad, 1e-12);
  OdometrySettings settings;
  settings.alpha[0] = 0.1;
  settings.alpha[1] = 0.05;
  settings.alpha[2] = 0.2;
  settings.alpha[3] = 0.02;
  const Pose2 ahead(1.0 + 0.2 * std::cos(0.6), 2.0 + 0.2 * std::sin(0.6), 0.55);
  const Eigen::Vector3d backwards = MotionNoiseVariances(m, settings);
  const Eigen::Vector3d forwards = MotionNoiseVariances(DecomposeMotion(from, ahead), settings);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(backwards[i], forwards[i], 1e-12) << i;
  // 2 m backwards in 1 cm steps with that noise: the heading stays within a few hundredths of a
  // radian (read as half turns, each step's rot1 noise alone would be sqrt(0.1)·π ≈ 1 rad).
  std::mt19937_64 rng(5);
  OdometryNoise odometry(from, settings);
  Pose2 truth = from;
  for (int i = 0; i < 200; ++i) {
    truth = Pose2(truth.x_m - 0.01 * std::cos(truth.theta_rad), truth.y_m - 0.01 * std::sin(truth.theta_rad),
                  truth.theta_rad);
    odometry.Update(truth, rng);
  }
  EXPECT_NEAR(frontend::NormalizeAngle(odometry.pose().theta_rad - truth.theta_rad), 0.0, 0.1);
}

// n noisy draws of one motion. With alpha = (0.1, 0.05, 0.2, 0.02) and (rot1, trans, rot2) =
// (0.3, 0.5, -0.2), the model's variances, worked by hand, are
//   rot1:  0.1·0.09 + 0.05·0.25          = 0.0215
//   trans: 0.2·0.25 + 0.02·(0.09 + 0.04) = 0.0526
//   rot2:  0.1·0.04 + 0.05·0.25          = 0.0165
// and every mean is the true value. The sample mean has standard error sigma/sqrt(n) and, for
// Gaussian noise, the sample variance has standard error sigma²·sqrt(2/(n-1)); the test allows
// 5 standard errors (a false alarm about once in 1.7 million runs per check).
TEST(OdometryNoiseTest, NoisyMotionHasTheModelsMeanAndVariance) {
  OdometrySettings settings;
  settings.alpha[0] = 0.1;
  settings.alpha[1] = 0.05;
  settings.alpha[2] = 0.2;
  settings.alpha[3] = 0.02;
  const OdometryMotion truth{0.3, 0.5, -0.2};
  const double expected_mean[3] = {0.3, 0.5, -0.2};
  const double expected_variance[3] = {0.0215, 0.0526, 0.0165};
  std::mt19937_64 rng(11);
  const int n = 40000;
  double sum[3] = {0, 0, 0}, sum_sq[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const OdometryMotion m = SampleNoisyMotion(truth, settings, rng);
    const double v[3] = {m.rot1_rad, m.trans_m, m.rot2_rad};
    for (int k = 0; k < 3; ++k) {
      sum[k] += v[k];
      sum_sq[k] += v[k] * v[k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / n;
    const double variance = (sum_sq[k] - n * mean * mean) / (n - 1);
    const double sigma2 = expected_variance[k];
    EXPECT_NEAR(mean, expected_mean[k], 5.0 * std::sqrt(sigma2 / n)) << "component " << k;
    EXPECT_NEAR(variance, sigma2, 5.0 * sigma2 * std::sqrt(2.0 / (n - 1))) << "component " << k;
  }
}

TEST(OdometryNoiseTest, StartsAtTheTrueStartAndIsExactWithoutNoise) {
  OdometrySettings exact;
  for (double& a : exact.alpha) a = 0.0;
  const Pose2 start(3.0, -1.0, 0.5);
  OdometryNoise odometry(start, exact);
  EXPECT_DOUBLE_EQ(odometry.pose().x_m, 3.0);
  EXPECT_DOUBLE_EQ(odometry.pose().theta_rad, 0.5);
  std::mt19937_64 rng(3);
  Pose2 truth = start;
  for (int i = 0; i < 100; ++i) {
    truth = truth.Compose(Pose2(0.02, 0.0, 0.01));
    odometry.Update(truth, rng);
  }
  EXPECT_NEAR(odometry.pose().x_m, truth.x_m, 1e-9);
  EXPECT_NEAR(odometry.pose().y_m, truth.y_m, 1e-9);
  EXPECT_NEAR(odometry.pose().theta_rad, truth.theta_rad, 1e-9);
}

TEST(OdometryNoiseTest, DriftsWithNoise) {
  const Pose2 start(0.0, 0.0, 0.0);
  OdometryNoise odometry(start, OdometrySettings());
  std::mt19937_64 rng(5);
  Pose2 truth = start;
  for (int i = 0; i < 500; ++i) {
    truth = truth.Compose(Pose2(0.004, 0.0, 0.0));
    odometry.Update(truth, rng);
  }
  // 2 m straight: the default alpha3 = 0.05 gives a per-step translation sd of
  // sqrt(0.05)·0.004 m, 0.0894·sqrt(500)·0.004 = 0.008 m over the run; the pose differs.
  EXPECT_GT((odometry.pose().Translation() - truth.Translation()).norm(), 1e-6);
}

}  // namespace
}  // namespace contextslam::eval
