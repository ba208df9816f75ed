#include "mapping/motion_model.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace contextslam::mapping {
namespace {

using frontend::Pose2;

const Pose2 kStart(1.0, 2.0, 0.3);  // heading ≠ 0, so a world-frame error would show
const Pose2 kDelta(0.5, 0.1, 0.2);

TEST(MotionModelTest, NoiseStdDevMatchesTheGMappingFormulaByHand) {
  // Defaults srr = 0.1, srt = 0.2, str = 0.1, stt = 0.2; sxy = 0.3·srr = 0.03. For
  // delta = (0.5, 0.1, 0.2):
  //   σx = srr·0.5 + srt·0.2 + sxy·0.1 = 0.05 + 0.04 + 0.003 = 0.093
  //   σy = srr·0.1 + srt·0.2 + sxy·0.5 = 0.01 + 0.04 + 0.015 = 0.065
  //   σθ = stt·0.2 + str·√(0.5² + 0.1²) = 0.04 + 0.1·√0.26
  const Eigen::Vector3d sigma = MotionModel(MotionModelOptions()).NoiseStdDev(kDelta);
  EXPECT_NEAR(sigma.x(), 0.093, 1e-12);
  EXPECT_NEAR(sigma.y(), 0.065, 1e-12);
  EXPECT_NEAR(sigma.z(), 0.04 + 0.1 * std::sqrt(0.26), 1e-12);
  // Standing still: the floor of 0.002 keeps the prior proper.
  const Eigen::Vector3d still = MotionModel(MotionModelOptions()).NoiseStdDev(Pose2());
  EXPECT_GT(still.minCoeff(), 0.0);
}

TEST(MotionModelTest, SampleMeanAndCovarianceMatchDeltaAndNoiseStdDev) {
  // n = 40000 draws; the noise of each is e = start⁻¹ ⊕ sample − delta in the start frame.
  // Bounds of 5 standard errors: mean σ/√n (5σ/200 = σ/40); variance σ²·√(2/n) (5·0.00707 =
  // 3.5 % of σ²); covariance of independent axes σᵢσⱼ/√n (σᵢσⱼ/40).
  const MotionModel model((MotionModelOptions()));
  const Eigen::Vector3d sigma = model.NoiseStdDev(kDelta);
  std::mt19937_64 rng(21);
  constexpr int kDraws = 40000;
  std::vector<Eigen::Vector3d> errors;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < kDraws; ++k) {
    const Pose2 moved = kStart.Between(model.Sample(kStart, kDelta, rng));
    errors.emplace_back(moved.x_m - kDelta.x_m, moved.y_m - kDelta.y_m,
                        frontend::NormalizeAngle(moved.theta_rad - kDelta.theta_rad));
    mean += errors.back() / kDraws;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& e : errors) covariance += (e - mean) * (e - mean).transpose() / (kDraws - 1);
  const double n = kDraws;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean(i), 0.0, 5.0 * sigma(i) / std::sqrt(n)) << "axis " << i;
    EXPECT_NEAR(covariance(i, i), sigma(i) * sigma(i), 5.0 * sigma(i) * sigma(i) * std::sqrt(2.0 / n)) << "axis " << i;
    for (int j = 0; j < i; ++j) {
      EXPECT_NEAR(covariance(i, j), 0.0, 5.0 * sigma(i) * sigma(j) / std::sqrt(n)) << i << "," << j;
    }
  }
}

TEST(MotionModelTest, LogPriorIsZeroAtTheMeanAndMinusHalfAtOneSigma) {
  const MotionModel model((MotionModelOptions()));
  const Eigen::Vector3d sigma = model.NoiseStdDev(kDelta);
  // The mean: start ⊕ delta.
  EXPECT_NEAR(model.LogPrior(kStart.Compose(kDelta), kStart, kDelta), 0.0, 1e-12);
  // One σ along the start frame's x (not the world's): −½·1². Along y and θ the same; 2σ
  // along x is −½·2² = −2; one σ on every axis is −3/2.
  auto at = [&](double ex, double ey, double et) {
    return model.LogPrior(kStart.Compose(Pose2(kDelta.x_m + ex, kDelta.y_m + ey, kDelta.theta_rad + et)), kStart,
                          kDelta);
  };
  EXPECT_NEAR(at(sigma.x(), 0.0, 0.0), -0.5, 1e-9);
  EXPECT_NEAR(at(-sigma.x(), 0.0, 0.0), -0.5, 1e-9);
  EXPECT_NEAR(at(0.0, sigma.y(), 0.0), -0.5, 1e-9);
  EXPECT_NEAR(at(0.0, 0.0, sigma.z()), -0.5, 1e-9);
  EXPECT_NEAR(at(2.0 * sigma.x(), 0.0, 0.0), -2.0, 1e-9);
  EXPECT_NEAR(at(sigma.x(), sigma.y(), sigma.z()), -1.5, 1e-9);
  // A world-frame offset of σx along world x is not one σ along the start frame's x.
  const Pose2 mean_pose = kStart.Compose(kDelta);
  const Pose2 world_shift(mean_pose.x_m + sigma.x(), mean_pose.y_m, mean_pose.theta_rad);
  EXPECT_GT(std::abs(model.LogPrior(world_shift, kStart, kDelta) + 0.5), 0.01);
}

}  // namespace
}  // namespace contextslam::mapping
