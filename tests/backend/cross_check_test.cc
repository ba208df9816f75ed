#include "backend/cross_check.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

TEST(CrossCheckTest, MeansMaximaAndTheKeyframesBeyondTheThresholds) {
  const std::vector<frontend::Pose2> filter = {{0, 0, 0}, {1, 0, 0}, {2, 0, 3.1}};
  const std::vector<frontend::Pose2> graph = {{0, 0, 0}, {1, 0.3, 0}, {2, 0, -3.1}};
  const CrossCheck check = CompareTrajectories(filter, graph, {});  // 0.25 m, 0.05 rad
  EXPECT_NEAR(check.max_translation_m, 0.3, 1e-12);
  EXPECT_NEAR(check.mean_translation_m, 0.1, 1e-12);
  // 3.1 and -3.1 rad are 2π - 6.2 ≈ 0.083 rad apart across ±π, not 6.2.
  EXPECT_NEAR(check.max_rotation_rad, 2 * M_PI - 6.2, 1e-9);
  EXPECT_EQ(check.disagreeing_keyframes, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(check.verdict, CrossCheckVerdict::kDisagree);
  EXPECT_EQ(CompareTrajectories(filter, filter, {}).verdict, CrossCheckVerdict::kAgree);
  EXPECT_STREQ(CrossCheckVerdictName(CrossCheckVerdict::kDisagree), "disagree");
}

}  // namespace
}  // namespace contextslam::backend
