#include "frontend/legs/cluster_features.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/frontend/legs/synthetic_scan.h"

namespace contextslam::frontend::legs {
namespace {

using testing::CastScan;

TEST(ClusterFeaturesTest, ACircleHasItsRadiusAndCurvature) {
  // A 0.1 m leg 1.5 m ahead with a wall 4 m behind.
  const LaserScan scan = CastScan({{{4.0, -3.0}, {4.0, 3.0}}}, {{{1.5, 0.0}, 0.1}});
  const std::vector<ScanCluster> clusters = ClusterScan(scan);
  ASSERT_EQ(clusters.size(), 3u);
  const ScanCluster& leg = clusters[1];
  const ClusterFeatures f = ComputeFeatures(scan, leg);
  EXPECT_EQ(f[kPoints], static_cast<float>(leg.size()));
  EXPECT_GE(f[kPoints], 5.0f);
  EXPECT_NEAR(f[kRadius], 0.1, 1e-3);
  EXPECT_LT(f[kCircularity], 1e-4);
  EXPECT_NEAR(f[kMeanCurvature], 1.0 / 0.1, 0.5);  // bulging toward the laser: positive
  EXPECT_GT(f[kLinearity], 1e-3);
  EXPECT_NEAR(f[kDistance], 1.5 - 0.1 + 0.01, 0.03);
  // The wall lies ~2.5 m behind on both sides.
  EXPECT_NEAR(f[kJumpBefore], 2.5, 0.1);
  EXPECT_NEAR(f[kJumpAfter], 2.5, 0.1);
  EXPECT_LT(f[kWidth], 0.2f);
}

TEST(ClusterFeaturesTest, ALineIsStraightAndAsLongAsItIs) {
  // A 1 m stretch of wall 2 m ahead, nothing else (no-returns on both sides).
  const LaserScan scan = CastScan({{{2.0, -0.5}, {2.0, 0.5}}}, {});
  const std::vector<ScanCluster> clusters = ClusterScan(scan);
  ASSERT_EQ(clusters.size(), 1u);
  const ClusterFeatures f = ComputeFeatures(scan, clusters[0]);
  EXPECT_LT(f[kLinearity], 1e-5);
  EXPECT_FLOAT_EQ(f[kRadius], static_cast<float>(kMaxRadiusM));
  EXPECT_NEAR(f[kMeanCurvature], 0.0, 1e-3);
  // The beams land within one beam spacing (3.5 cm) of the segment's ends.
  EXPECT_NEAR(f[kWidth], 1.0, 0.08);
  EXPECT_NEAR(f[kLength], f[kWidth], 1e-4);
  EXPECT_NEAR(f[kSpread], 1.0 / std::sqrt(12.0), 0.03);  // uniform points on a 1 m segment
  EXPECT_FLOAT_EQ(f[kJumpBefore], static_cast<float>(kMaxJumpM));
  EXPECT_FLOAT_EQ(f[kJumpAfter], static_cast<float>(kMaxJumpM));
  EXPECT_EQ(FeatureNames().size(), static_cast<std::size_t>(kFeatureCount));
}

}  // namespace
}  // namespace contextslam::frontend::legs
