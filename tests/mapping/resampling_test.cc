#include "mapping/resampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

std::vector<int> CopyCounts(const std::vector<std::size_t>& indices, std::size_t n) {
  std::vector<int> counts(n, 0);
  for (const std::size_t i : indices) {
    EXPECT_LT(i, n);
    if (i < n) ++counts[i];
  }
  return counts;
}

TEST(ResamplingTest, LowVarianceResampleCopiesExactlyNTimesWeightWhenThatIsAnInteger) {
  // N·w = 8·{0.5, 0.25, 0.125, 0.125} = {4, 2, 1, 1}: systematic resampling puts one pointer
  // in each 1/8 slice, so every particle gets exactly N·w pointers, whatever the offset.
  const std::vector<double> weights = {0.5, 0.25, 0.125, 0.125, 0.0, 0.0, 0.0, 0.0};
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    std::mt19937_64 rng(seed);
    const std::vector<std::size_t> indices = LowVarianceResample(weights, rng);
    ASSERT_EQ(indices.size(), 8u);
    EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
    EXPECT_EQ(CopyCounts(indices, 8), (std::vector<int>{4, 2, 1, 1, 0, 0, 0, 0})) << "seed " << seed;
  }
}

TEST(ResamplingTest, LowVarianceResampleCopiesFloorOrCeilOfNTimesWeightForRandomWeights) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> size(1, 60);
  std::exponential_distribution<double> exponential(1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = static_cast<std::size_t>(size(rng));
    std::vector<double> weights(n);
    for (double& w : weights) w = exponential(rng) * (trial % 3 == 0 ? exponential(rng) : 1.0);
    const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
    for (double& w : weights) w /= sum;
    const std::vector<std::size_t> indices = LowVarianceResample(weights, rng);
    ASSERT_EQ(indices.size(), n);
    EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
    const std::vector<int> counts = CopyCounts(indices, n);
    for (std::size_t i = 0; i < n; ++i) {
      const double expected = static_cast<double>(n) * weights[i];
      // 1e-9 absorbs the rounding of the cumulative sums when N·w is (nearly) an integer.
      EXPECT_GE(counts[i], std::floor(expected - 1e-9)) << "trial " << trial << " particle " << i;
      EXPECT_LE(counts[i], std::ceil(expected + 1e-9)) << "trial " << trial << " particle " << i;
    }
  }
}

TEST(ResamplingTest, LowVarianceResampleIsUnbiasedOverSeeds) {
  // N = 3, w = {0.1, 0.3, 0.6}: expected copies N·w = {0.3, 0.9, 1.8}. A count is ⌊Nw⌋ or
  // ⌈Nw⌉, so its variance is at most 1/4 and the mean of 20000 seeds has a standard error of at
  // most 0.5/√20000 ≈ 0.0035; 5 standard errors is 0.018.
  const std::vector<double> weights = {0.1, 0.3, 0.6};
  std::vector<double> mean(3, 0.0);
  constexpr int kSeeds = 20000;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const std::vector<int> counts = CopyCounts(LowVarianceResample(weights, rng), 3);
    for (int i = 0; i < 3; ++i) mean[i] += counts[i] / static_cast<double>(kSeeds);
  }
  EXPECT_NEAR(mean[0], 0.3, 0.018);
  EXPECT_NEAR(mean[1], 0.9, 0.018);
  EXPECT_NEAR(mean[2], 1.8, 0.018);
}

TEST(ResamplingTest, NormalizeLogWeightsMatchesHandComputedWeights) {
  // log w = log{1, 2, 3, 4} + c: with gain 1 the weights are {1, 2, 3, 4}/10 whatever c; with
  // gain 1/2 they are {1, √2, √3, 2}/(3 + √2 + √3).
  for (const double c : {0.0, -1000.0, 800.0}) {
    const std::vector<double> log_weights = {c, c + std::log(2.0), c + std::log(3.0), c + std::log(4.0)};
    const std::vector<double> w = NormalizeLogWeights(log_weights, 1.0);
    ASSERT_EQ(w.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], (i + 1) / 10.0, 1e-12) << "c " << c;
    const std::vector<double> half = NormalizeLogWeights(log_weights, 0.5);
    const double sum = 3.0 + std::sqrt(2.0) + std::sqrt(3.0);
    EXPECT_NEAR(half[0], 1.0 / sum, 1e-12);
    EXPECT_NEAR(half[1], std::sqrt(2.0) / sum, 1e-12);
    EXPECT_NEAR(half[2], std::sqrt(3.0) / sum, 1e-12);
    EXPECT_NEAR(half[3], 2.0 / sum, 1e-12);
  }
  EXPECT_TRUE(NormalizeLogWeights({}, 1.0).empty());
}

TEST(ResamplingTest, EffectiveSampleSizeMatchesHandComputedValues) {
  // 1/Σw²: {0.1, 0.2, 0.3, 0.4} → 1/0.3; uniform over 5 → 5; one particle with all → 1.
  EXPECT_NEAR(EffectiveSampleSize({0.1, 0.2, 0.3, 0.4}), 1.0 / 0.3, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize(std::vector<double>(5, 0.2)), 5.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({0.0, 1.0, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({0.5, 0.5}), 2.0, 1e-12);
}

TEST(ResamplingTest, LogWeightsSurviveTenThousandUpdatesWithoutUnderflow) {
  // Five particles, each update adding log-likelihood −500 − 1e-4·i to particle i. After 10⁴
  // updates the log weights are about −5·10⁶ − i: exp() of them is 0 in double (it underflows
  // below −745), but their differences are −i, so the normalised weights must be
  // e^−i / Σ_j e^−j. Summing 10⁴ terms of ~500 rounds each sum by ~10⁴·ulp(5e6) ≈ 1e-5, hence
  // the 1e-4 relative tolerance.
  constexpr int kParticles = 5;
  std::vector<double> log_weights(kParticles, 0.0);
  for (int update = 0; update < 10000; ++update) {
    for (int i = 0; i < kParticles; ++i) log_weights[i] += -500.0 - 1e-4 * i;
  }
  EXPECT_EQ(std::exp(log_weights[0]), 0.0);  // why log space is needed
  const std::vector<double> w = NormalizeLogWeights(log_weights, 1.0);
  double z = 0.0;
  for (int j = 0; j < kParticles; ++j) z += std::exp(-static_cast<double>(j));
  double sum = 0.0;
  for (int i = 0; i < kParticles; ++i) {
    ASSERT_TRUE(std::isfinite(w[i]));
    EXPECT_NEAR(w[i], std::exp(-static_cast<double>(i)) / z, 1e-4 * w[i]) << "particle " << i;
    if (i > 0) {
      EXPECT_LT(w[i], w[i - 1]);
    }
    sum += w[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // With the filter's flattening gain (1 / (3 · 30)), still finite, normalised and ordered.
  const std::vector<double> flat = NormalizeLogWeights(log_weights, 1.0 / 90.0);
  EXPECT_NEAR(std::accumulate(flat.begin(), flat.end(), 0.0), 1.0, 1e-12);
  for (int i = 1; i < kParticles; ++i) {
    EXPECT_LT(flat[i], flat[i - 1]);
  }
  EXPECT_NEAR(flat[1] / flat[0], std::exp(-1.0 / 90.0), 1e-6);
}

}  // namespace
}  // namespace contextslam::mapping
