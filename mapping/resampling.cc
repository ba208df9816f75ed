#include "mapping/resampling.h"

#include <algorithm>
#include <cmath>

namespace contextslam::mapping {

std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double gain) {
  std::vector<double> weights(log_weights.size(), 0.0);
  if (log_weights.empty()) return weights;
  const double top = *std::max_element(log_weights.begin(), log_weights.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < log_weights.size(); ++i) {
    weights[i] = std::exp(gain * (log_weights[i] - top));
    sum += weights[i];
  }
  for (double& w : weights) w /= sum;
  return weights;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double sum_squares = 0.0;
  for (const double w : weights) sum_squares += w * w;
  return sum_squares > 0.0 ? 1.0 / sum_squares : 0.0;
}

std::vector<std::size_t> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng) {
  const std::size_t n = weights.size();
  std::vector<std::size_t> indices;
  indices.reserve(n);
  if (n == 0) return indices;
  const double step = 1.0 / static_cast<double>(n);
  std::uniform_real_distribution<double> uniform(0.0, step);
  double target = uniform(rng);
  double cumulative = weights[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    while (target > cumulative && i + 1 < n) cumulative += weights[++i];
    indices.push_back(i);
    target += step;
  }
  return indices;
}

}  // namespace contextslam::mapping
