#include "mapping/gaussian_proposal.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace contextslam::mapping {
namespace {

using frontend::Pose2;

// log N(x; center, Σ) up to a constant, with the heading difference wrapped.
std::function<double(const Pose2&)> GaussianTarget(const Pose2& center, const Eigen::Matrix3d& sigma) {
  const Eigen::Matrix3d information = sigma.inverse();
  return [center, information](const Pose2& x) {
    const Eigen::Vector3d e(x.x_m - center.x_m, x.y_m - center.y_m,
                            frontend::NormalizeAngle(x.theta_rad - center.theta_rad));
    return -0.5 * e.dot(information * e) - 1000.0;  // the offset must not matter
  };
}

TEST(GaussianProposalTest, MeanAndCovarianceMatchAnExactGaussianTarget) {
  // A correlated Gaussian 4–6 mm / 4 mrad around a centre offset from x* (and across θ = ±π:
  // x* at 3.13 rad, the centre at 3.13 + 0.02 − 2π). The grid ±0.05 in steps of 0.0025 reaches
  // ≥ 5σ past the centre and samples every σ/2 or finer: truncation beyond 5σ changes the mean by
  // ~σ·1e-4 and the covariance by ~1e-3 relative, the grid spacing by far less (Poisson
  // summation: exp(−2π²σ²/h²) ≈ 1e-17). Hence 2e-6 on the mean and 2 % on the covariance.
  const Pose2 matched(1.0, -2.0, 3.13);
  const Pose2 center(1.004, -2.003, 3.13 + 0.02);  // wraps to 3.15 − 2π
  Eigen::Matrix3d sigma;
  sigma << 0.006 * 0.006, 0.3 * 0.006 * 0.005, 0.0, 0.3 * 0.006 * 0.005, 0.005 * 0.005, 0.2 * 0.005 * 0.004, 0.0,
      0.2 * 0.005 * 0.004, 0.004 * 0.004;
  GaussianProposalOptions options;
  options.linear_range_m = 0.05;
  options.linear_step_m = 0.0025;
  options.angular_range_rad = 0.05;
  options.angular_step_rad = 0.0025;
  std::vector<double> evaluated;
  const auto target = GaussianTarget(center, sigma);
  const GaussianProposal proposal = ComputeGaussianProposal(matched, options, [&](const Pose2& x) {
    evaluated.push_back(target(x));
    return evaluated.back();
  });
  EXPECT_EQ(evaluated.size(), 41u * 41u * 41u);  // (2·0.05/0.0025 + 1)³
  EXPECT_NEAR(proposal.mean.x_m, center.x_m, 2e-6);
  EXPECT_NEAR(proposal.mean.y_m, center.y_m, 2e-6);
  EXPECT_NEAR(frontend::NormalizeAngle(proposal.mean.theta_rad - center.theta_rad), 0.0, 2e-6);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(proposal.covariance(i, j), sigma(i, j), 0.02 * std::sqrt(sigma(i, i) * sigma(j, j))) << i << "," << j;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(proposal.covariance);
  EXPECT_GE(eigen.eigenvalues().minCoeff(), 0.0);
  // log n_μ = log Σ exp(evaluated), summed here naively in long double (−1000 − small values
  // stay far from the long double underflow at about −11355).
  long double sum = 0.0L;
  for (const double v : evaluated) sum += std::exp(static_cast<long double>(v));
  EXPECT_NEAR(proposal.log_normalizer, static_cast<double>(std::log(sum)), 1e-9);
}

TEST(GaussianProposalTest, DefaultGridEvaluatesTwentySevenPosesAndGivesAPositiveSemidefiniteCovariance) {
  // Defaults: ±0.01 m in steps of 0.01 and ±0.005 rad in steps of 0.005: 3 × 3 × 3 poses.
  std::vector<Pose2> poses;
  std::vector<double> values;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gaussian(0.0, 3.0);
  const GaussianProposal proposal =
      ComputeGaussianProposal(Pose2(0.5, 0.5, 0.0), GaussianProposalOptions(), [&](const Pose2& x) {
        poses.push_back(x);
        values.push_back(-700.0 + gaussian(rng));  // an arbitrary, rough target
        return values.back();
      });
  ASSERT_EQ(poses.size(), 27u);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(proposal.covariance);
  EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-18);
  // exp(−700 ± 10) is ~1e-304: a linear-space sum would lose it, the log space one does not.
  long double sum = 0.0L;
  for (const double v : values) sum += std::exp(static_cast<long double>(v));
  EXPECT_NEAR(proposal.log_normalizer, static_cast<double>(std::log(sum)), 1e-9);
  // The mean is the weighted mean of the poses: inside their box.
  EXPECT_GE(proposal.mean.x_m, 0.49 - 1e-12);
  EXPECT_LE(proposal.mean.x_m, 0.51 + 1e-12);
}

TEST(GaussianProposalTest, SamplesHaveTheProposalMeanAndCovariance) {
  // n = 40000 draws of N(μ, Σ): the mean within 5σ/√n, the covariance within
  // 5·√((Σii Σjj + Σij²)/n), the standard error of a sample covariance.
  GaussianProposal proposal;
  proposal.mean = Pose2(2.0, -1.0, 0.5);
  proposal.covariance << 0.01 * 0.01, 0.5 * 0.01 * 0.02, 0.0, 0.5 * 0.01 * 0.02, 0.02 * 0.02, 0.0, 0.0, 0.0,
      0.01 * 0.01;
  std::mt19937_64 rng(8);
  constexpr int kDraws = 40000;
  std::vector<Eigen::Vector3d> draws;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < kDraws; ++k) {
    const Pose2 x = SampleGaussianProposal(proposal, rng);
    draws.emplace_back(x.x_m - 2.0, x.y_m + 1.0, frontend::NormalizeAngle(x.theta_rad - 0.5));
    mean += draws.back() / kDraws;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& d : draws) covariance += (d - mean) * (d - mean).transpose() / (kDraws - 1);
  const Eigen::Matrix3d& s = proposal.covariance;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean(i), 0.0, 5.0 * std::sqrt(s(i, i) / kDraws)) << "axis " << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(covariance(i, j), s(i, j), 5.0 * std::sqrt((s(i, i) * s(j, j) + s(i, j) * s(i, j)) / kDraws))
          << i << "," << j;
    }
  }
}

TEST(GaussianProposalTest, LogSumExpIsExactWhereExpUnderOrOverflows) {
  // log(e^a + e^a) = a + log 2, for a where e^a is 0 or ∞ in double.
  EXPECT_NEAR(LogSumExp({-1e6, -1e6}), -1e6 + std::log(2.0), 1e-9);
  EXPECT_NEAR(LogSumExp({1e6, 1e6}), 1e6 + std::log(2.0), 1e-9);
  EXPECT_NEAR(LogSumExp({-1e6}), -1e6, 1e-9);
  // log(1 + 2 + 3) = log 6, shifted.
  EXPECT_NEAR(LogSumExp({-800.0, -800.0 + std::log(2.0), -800.0 + std::log(3.0)}), -800.0 + std::log(6.0), 1e-9);
  EXPECT_EQ(LogSumExp({}), -std::numeric_limits<double>::infinity());
  const double minus_infinity = -std::numeric_limits<double>::infinity();
  EXPECT_NEAR(LogSumExp({minus_infinity, 0.0}), 0.0, 1e-12);
}

}  // namespace
}  // namespace contextslam::mapping
