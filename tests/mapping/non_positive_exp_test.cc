#include "mapping/non_positive_exp.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

// Within a few units in the last place of std::exp: the Taylor remainder is 4.7e-16 and the
// table's nodes and the polynomial's rounding add a few ulp (2.2e-16 each).
TEST(NonPositiveExpTest, MatchesStdExpToAFewUlps) {
  const NonPositiveExp exp_of;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-NonPositiveExp::kRange, 0.0);
  for (int i = 0; i < 200000; ++i) {
    const double v = x(rng);
    ASSERT_NEAR(exp_of(v), std::exp(v), 2e-15 * std::exp(v)) << v;
  }
  // The nodes themselves, the midpoints between them, and the ends of the table.
  for (int j = 0; j <= NonPositiveExp::kRange * NonPositiveExp::kNodesPerUnit; ++j) {
    for (const double v : {-j / 64.0, -(j + 0.5) / 64.0}) {
      ASSERT_NEAR(exp_of(v), std::exp(v), 2e-15 * std::exp(v)) << v;
    }
  }
  EXPECT_EQ(exp_of(0.0), 1.0);
}

TEST(NonPositiveExpTest, BeyondTheTableItIsStdExp) {
  const NonPositiveExp exp_of;
  for (const double v : {-16.02, -20.0, -700.0, -800.0}) EXPECT_EQ(exp_of(v), std::exp(v)) << v;
  EXPECT_EQ(exp_of(-INFINITY), 0.0);
}

}  // namespace
}  // namespace contextslam::mapping
