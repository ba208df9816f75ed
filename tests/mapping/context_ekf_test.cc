#include "mapping/context_ekf.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace contextslam::mapping {
namespace {

using frontend::Pose2;

constexpr double kHandTolerance = 1e-9;

ContextSensorNoise Noise(double sigma_range_m, double sigma_bearing_rad) {
  ContextSensorNoise noise;
  noise.sigma_range_m = sigma_range_m;
  noise.sigma_bearing_rad = sigma_bearing_rad;
  return noise;
}

ContextLandmark Landmark(const Eigen::Vector2d& mean_m, const Eigen::Matrix2d& covariance) {
  ContextLandmark landmark;
  landmark.text = "PASTA";
  landmark.mean_m = mean_m;
  landmark.covariance = covariance;
  landmark.observations = 1;
  return landmark;
}

TEST(ContextEkfTest, UpdateMatchesHandComputedExampleWhenLandmarkIsAhead) {
  // Robot at the origin facing +x; landmark prior N((2, 0), diag(0.04, 0.09)); R = diag(0.05²,
  // 0.05²) = diag(0.0025, 0.0025); measured r = 2.1, bearing 0.05.
  //   h = (2, 0). J = [dx/r dy/r; -dy/r² dx/r²] = [1 0; 0 0.5].
  //   y = (2.1 - 2, 0.05 - 0) = (0.1, 0.05).
  //   Q = JΣJᵀ + R = diag(0.04 + 0.0025, 0.25·0.09 + 0.0025) = diag(0.0425, 0.025).
  //   K = ΣJᵀQ⁻¹ = diag(0.04 / 0.0425, 0.09·0.5 / 0.025) = diag(16/17, 1.8).
  //   mean = (2 + 0.1·16/17, 1.8·0.05) = (2 + 1.6/17, 0.09).
  //   I − KJ = diag(1/17, 1 − 0.9) = diag(1/17, 0.1).
  //   Joseph: Σ' = (I−KJ)Σ(I−KJ)ᵀ + KRKᵀ
  //     xx = 0.04/289 + (256/289)·0.0025 = 0.68/289 (= 0.04·0.0025/0.0425, the scalar fusion)
  //     yy = 0.01·0.09 + 3.24·0.0025 = 0.009, xy = 0.
  //   d² = 0.1²/0.0425 + 0.05²/0.025 = 0.01/0.0425 + 0.1.
  const ContextSensorNoise noise = Noise(0.05, 0.05);
  const Pose2 pose(0.0, 0.0, 0.0);
  ContextLandmark landmark = Landmark({2.0, 0.0}, Eigen::Vector2d(0.04, 0.09).asDiagonal());
  const RangeBearing measured(2.1, 0.05);

  Eigen::Vector2d y;
  Eigen::Matrix2d q;
  landmark.Innovation(measured, pose, noise, &y, &q);
  EXPECT_NEAR(y(0), 0.1, kHandTolerance);
  EXPECT_NEAR(y(1), 0.05, kHandTolerance);
  EXPECT_NEAR(q(0, 0), 0.0425, kHandTolerance);
  EXPECT_NEAR(q(1, 1), 0.025, kHandTolerance);
  EXPECT_NEAR(q(0, 1), 0.0, kHandTolerance);
  EXPECT_NEAR(landmark.MahalanobisSquared(measured, pose, noise), 0.01 / 0.0425 + 0.1, kHandTolerance);

  landmark.Update(measured, pose, noise);
  EXPECT_NEAR(landmark.mean_m.x(), 2.0 + 1.6 / 17.0, kHandTolerance);
  EXPECT_NEAR(landmark.mean_m.y(), 0.09, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(0, 0), 0.68 / 289.0, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(1, 1), 0.009, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(0, 1), 0.0, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(1, 0), 0.0, kHandTolerance);
  EXPECT_EQ(landmark.observations, 2);
}

TEST(ContextEkfTest, UpdateMatchesHandComputedExampleWhenLandmarkIsToTheLeft) {
  // Same prior shape, landmark at (0, 2): range now constrains y, bearing constrains x.
  //   J = [0 1; -2/4 0] = [0 1; -0.5 0].   JΣJᵀ = diag(0.09, 0.25·0.04) = diag(0.09, 0.01).
  //   Q = diag(0.0925, 0.0125).   y = (2.1 − 2, (π/2 + 0.05) − π/2) = (0.1, 0.05).
  //   ΣJᵀ = [0 −0.02; 0.09 0], K = ΣJᵀQ⁻¹ = [0 −1.6; 36/37 0].
  //   mean = (0 − 1.6·0.05, 2 + 0.1·36/37) = (−0.08, 2 + 3.6/37): a larger bearing turns the
  //   landmark counter-clockwise, towards −x.
  //   I − KJ = diag(1 − 0.8, 1 − 36/37) = diag(0.2, 1/37).
  //   Σ'xx = 0.04·0.04 + 2.56·0.0025 = 0.008;  Σ'yy = (0.09 + 0.0025·1296)/1369 = 3.33/1369.
  const ContextSensorNoise noise = Noise(0.05, 0.05);
  ContextLandmark landmark = Landmark({0.0, 2.0}, Eigen::Vector2d(0.04, 0.09).asDiagonal());
  landmark.Update(RangeBearing(2.1, M_PI / 2.0 + 0.05), Pose2(0.0, 0.0, 0.0), noise);
  EXPECT_NEAR(landmark.mean_m.x(), -0.08, kHandTolerance);
  EXPECT_NEAR(landmark.mean_m.y(), 2.0 + 3.6 / 37.0, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(0, 0), 0.008, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(1, 1), 3.33 / 1369.0, kHandTolerance);
  EXPECT_NEAR(landmark.covariance(0, 1), 0.0, kHandTolerance);
}

// Central difference of h with respect to the landmark, the bearing difference wrapped (h
// wraps to (−π, π], so a raw difference across ±π would be 2π off).
Eigen::Matrix2d NumericJacobian(const Eigen::Vector2d& landmark, const Pose2& pose) {
  constexpr double kStep = 1e-6;
  Eigen::Matrix2d j;
  for (int c = 0; c < 2; ++c) {
    Eigen::Vector2d plus = landmark, minus = landmark;
    plus(c) += kStep;
    minus(c) -= kStep;
    const RangeBearing hp = PredictRangeBearing(plus, pose), hm = PredictRangeBearing(minus, pose);
    j(0, c) = (hp(0) - hm(0)) / (2.0 * kStep);
    j(1, c) = frontend::NormalizeAngle(hp(1) - hm(1)) / (2.0 * kStep);
  }
  return j;
}

TEST(ContextEkfTest, PredictionAndJacobianAgreeWithGeometryAndCentralDifferences) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0), angle(-M_PI, M_PI), range(0.5, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 pose(coordinate(rng), coordinate(rng), angle(rng));
    // Every fourth landmark straight behind the robot, its bearing within 1e-3 of ±π.
    const double bearing = trial % 4 == 0 ? M_PI + (trial % 8 == 0 ? 1e-3 : -1e-3) : angle(rng);
    const double r = range(rng);
    const Eigen::Vector2d landmark(pose.x_m + r * std::cos(pose.theta_rad + bearing),
                                   pose.y_m + r * std::sin(pose.theta_rad + bearing));
    const RangeBearing h = PredictRangeBearing(landmark, pose);
    EXPECT_NEAR(h(0), r, 1e-9) << "trial " << trial;
    EXPECT_NEAR(frontend::NormalizeAngle(h(1) - bearing), 0.0, 1e-9) << "trial " << trial;
    EXPECT_GT(h(1), -M_PI);
    EXPECT_LE(h(1), M_PI);
    // Central differences with step 1e-6 at r ≥ 0.5 are accurate to ~1e-9 (truncation ~h²/r³,
    // rounding ~1e-16/1e-6).
    const Eigen::Matrix2d analytic = MeasurementJacobian(landmark, pose);
    const Eigen::Matrix2d numeric = NumericJacobian(landmark, pose);
    EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial << "\nanalytic\n"
                                                                << analytic << "\nnumeric\n"
                                                                << numeric;
  }
}

TEST(ContextEkfTest, BearingInnovationIsWrappedWhenItCrossesPi) {
  // Predicted bearing −3.1, measured +3.1: the two directions are 2π − 6.2 ≈ 0.0832 rad apart,
  // measured clockwise of predicted, so y_θ = 6.2 − 2π ≈ −0.0832, not 6.2.
  const ContextSensorNoise noise = Noise(0.05, 0.05);
  const Pose2 pose(1.0, -1.0, 0.0);
  const Eigen::Vector2d mean(pose.x_m + 2.0 * std::cos(-3.1), pose.y_m + 2.0 * std::sin(-3.1));
  ContextLandmark landmark = Landmark(mean, Eigen::Vector2d(0.01, 0.01).asDiagonal());
  const RangeBearing measured(2.0, 3.1);
  Eigen::Vector2d y;
  Eigen::Matrix2d q;
  landmark.Innovation(measured, pose, noise, &y, &q);
  EXPECT_NEAR(y(0), 0.0, 1e-12);
  EXPECT_NEAR(y(1), 6.2 - 2.0 * M_PI, 1e-9);
  // The update then moves the landmark by a fraction of the 0.17 m arc between the two
  // directions, not across the robot.
  landmark.Update(measured, pose, noise);
  const Eigen::Vector2d seen(pose.x_m + 2.0 * std::cos(3.1), pose.y_m + 2.0 * std::sin(3.1));
  EXPECT_LT((landmark.mean_m - mean).norm(), (seen - mean).norm() + 1e-9);
  EXPECT_LT((landmark.mean_m - seen).norm(), (seen - mean).norm());
}

TEST(ContextEkfTest, InitializeThenSameMeasurementKeepsMeanAndHalvesCovariance) {
  // Initialize inverts h: ρ = g(z), Σ0 = G R Gᵀ (+1e-6 I), G = ∂g/∂z. At ρ, J = ∂h/∂ρ = G⁻¹, so
  // the same measurement again gives y = 0, Q = JΣ0Jᵀ + R ≈ 2R and K ≈ G/2, hence Σ1 ≈ Σ0/2:
  // two equal independent measurements halve the variance. The 1e-6 I jitter changes Σ1 by
  // about 1e-6/4 (first order of (Σ0⁻¹ + (GRGᵀ)⁻¹)⁻¹ in the jitter), against entries ~1e-3.
  const ContextSensorNoise noise = Noise(0.05, 0.05);
  const Pose2 pose(0.5, -0.3, 0.7);
  const RangeBearing measured(2.3, -0.4);
  ContextLandmark landmark = ContextLandmark::Initialize("TEA", measured, pose, noise);
  EXPECT_EQ(landmark.text, "TEA");
  EXPECT_EQ(landmark.observations, 1);
  const double angle = 0.7 - 0.4;
  EXPECT_NEAR(landmark.mean_m.x(), 0.5 + 2.3 * std::cos(angle), 1e-12);
  EXPECT_NEAR(landmark.mean_m.y(), -0.3 + 2.3 * std::sin(angle), 1e-12);
  const Eigen::Vector2d mean0 = landmark.mean_m;
  const Eigen::Matrix2d sigma0 = landmark.covariance;

  landmark.Update(measured, pose, noise);
  EXPECT_NEAR((landmark.mean_m - mean0).norm(), 0.0, 1e-9);
  EXPECT_LT((landmark.covariance - 0.5 * sigma0).cwiseAbs().maxCoeff(), 1e-6) << "before\n"
                                                                              << sigma0 << "\nafter\n"
                                                                              << landmark.covariance;
  // Shrinks in every direction: Σ0 − Σ1 is positive definite.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> shrink(sigma0 - landmark.covariance);
  EXPECT_GT(shrink.eigenvalues().minCoeff(), 0.0);
}

TEST(ContextEkfTest, CovarianceStaysSymmetricPositiveDefiniteOverManyUpdates) {
  // 2000 noisy measurements of a landmark at (3, 1) from poses scattered around it, some
  // with the landmark behind (bearings near ±π). The covariance must stay symmetric and
  // positive definite, never grow (each update only adds information), and the mean must
  // converge: with σ ≈ 0.05 per axis per measurement, 2000 measurements give ~0.05/√2000
  // ≈ 0.001 m; 0.02 m leaves room for the linearisation of the early updates.
  const ContextSensorNoise noise = Noise(0.05, 0.05);
  const Eigen::Vector2d truth(3.0, 1.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset(-3.0, 3.0), angle(-M_PI, M_PI);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  ContextLandmark landmark = ContextLandmark::Initialize("SOUP", RangeBearing(2.0, 0.3), Pose2(1.0, 0.5, 0.0), noise);
  double previous_trace = landmark.covariance.trace();
  for (int k = 0; k < 2000; ++k) {
    Pose2 pose(truth.x() + offset(rng), truth.y() + offset(rng), angle(rng));
    if ((truth - pose.Translation()).norm() < 0.5) continue;
    RangeBearing measured = PredictRangeBearing(truth, pose);
    measured(0) += noise.sigma_range_m * gaussian(rng);
    measured(1) = frontend::NormalizeAngle(measured(1) + noise.sigma_bearing_rad * gaussian(rng));
    landmark.Update(measured, pose, noise);
    const Eigen::Matrix2d& sigma = landmark.covariance;
    ASSERT_LE(std::abs(sigma(0, 1) - sigma(1, 0)), 1e-15) << "update " << k;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(sigma);
    ASSERT_GT(eigen.eigenvalues().minCoeff(), 0.0) << "update " << k << "\n" << sigma;
    ASSERT_LE(sigma.trace(), previous_trace * (1.0 + 1e-12)) << "update " << k;
    previous_trace = sigma.trace();
  }
  EXPECT_LT((landmark.mean_m - truth).norm(), 0.02) << landmark.mean_m.transpose();
}

}  // namespace
}  // namespace contextslam::mapping
