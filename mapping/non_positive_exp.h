#pragma once

#include <array>
#include <cmath>

namespace contextslam::mapping {

// exp(x) for x ≤ 0, inline and without libm's call and range checks: the scan matcher's score
// takes one exponential per beam and candidate pose, a sixth of a filter run's time through
// libm. For −kRange ≤ x ≤ 0, e^x = e^(x_j) · e^(x − x_j) with x_j the multiple of 1/kNodesPerUnit
// nearest x, read from a table, and e^(x − x_j) by its Taylor polynomial of degree 5: with
// |x − x_j| ≤ 1/128 the polynomial's error is below (1/128)⁶ / 6! ≈ 4.7·10⁻¹⁶, so the result is
// within a few units in the last place of std::exp. Below −kRange it is std::exp.
class NonPositiveExp {
 public:
  static constexpr int kNodesPerUnit = 64;
  static constexpr int kRange = 16;

  NonPositiveExp() {
    for (int j = 0; j < kNodes; ++j) nodes_[j] = std::exp(-static_cast<double>(j) / kNodesPerUnit);
  }

  double operator()(double x) const {
    const double scaled = -x * kNodesPerUnit;  // ≥ 0
    if (!(scaled < kNodes - 1)) return std::exp(x);
    const int j = static_cast<int>(scaled + 0.5);  // the nearest node
    const double r = x + static_cast<double>(j) / kNodesPerUnit;
    const double taylor = 1.0 + r * (1.0 + r * (1.0 / 2 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120)))));
    return nodes_[j] * taylor;
  }

 private:
  static constexpr int kNodes = kRange * kNodesPerUnit + 1;
  std::array<double, kNodes> nodes_{};
};

}  // namespace contextslam::mapping
