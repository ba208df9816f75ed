#include "frontend/legs/scan_clusters.h"

#include <gtest/gtest.h>

#include "tests/frontend/legs/synthetic_scan.h"

namespace contextslam::frontend::legs {
namespace {

using testing::CastScan;

TEST(ClusterScanTest, SplitsAtARangeJump) {
  // A wall 3 m ahead and a box 1.5 m ahead in front of its middle.
  const LaserScan scan = CastScan({{{3.0, -2.0}, {3.0, 2.0}}, {{1.5, -0.2}, {1.5, 0.2}}}, {});
  const std::vector<ScanCluster> clusters = ClusterScan(scan);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_NEAR(clusters[1].Centroid().x(), 1.5, 1e-6);
  EXPECT_NEAR(clusters[0].Centroid().x(), 3.0, 1e-6);
  EXPECT_NEAR(clusters[2].Centroid().x(), 3.0, 1e-6);
  // Neighbouring clusters share no beam and every beam of a cluster is its own.
  EXPECT_LT(clusters[0].last_beam, clusters[1].first_beam);
  EXPECT_EQ(clusters[1].size(), clusters[1].last_beam - clusters[1].first_beam + 1);
}

TEST(ClusterScanTest, KeepsAWallSeenAtAGrazingAngleWhole) {
  // A wall 0.5 m to the left, running ahead to 9 m: beyond a few metres its points lie far
  // more than the gap threshold apart, yet they continue one straight line.
  const LaserScan scan = CastScan({{{-0.3, 0.5}, {9.0, 0.5}}}, {});
  const std::vector<ScanCluster> clusters = ClusterScan(scan);
  ASSERT_EQ(clusters.size(), 1u);
  // Beams sweep left: the far end comes first.
  EXPECT_GT(clusters[0].points_m.front().x(), 7.0);  // the first beam on it, 4° left
  EXPECT_LT(clusters[0].points_m.back().x(), 0.0);
  // The spacing at its far end is far above the gap threshold: the continuation kept it.
  const auto& p = clusters[0].points_m;
  const double far_gap = (p[1] - p[0]).norm();
  EXPECT_GT(far_gap, 3.0 * ClusterOptions().min_gap_m);
}

TEST(ClusterScanTest, DropsRunsShorterThanThreeBeamsAndBreaksAtNoReturns) {
  // A thin post (2 beams at most at 5 m) alone in front of nothing, and a wall.
  const LaserScan scan = CastScan({{{2.0, -3.0}, {2.0, -1.0}}}, {{{5.0, 2.0}, 0.03}});
  const std::vector<ScanCluster> clusters = ClusterScan(scan);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_LT(clusters[0].Centroid().y(), 0.0);
  ClusterOptions all;
  all.min_beams = 1;
  EXPECT_EQ(ClusterScan(scan, all).size(), 2u);
}

}  // namespace
}  // namespace contextslam::frontend::legs
