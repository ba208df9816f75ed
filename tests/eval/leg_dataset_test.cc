#include "eval/leg_dataset.h"

#include <fstream>

#include <gtest/gtest.h>

#include "eval/world_loader.h"
#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

TEST(LegDatasetTest, AClusterIsALegWhenMostOfItsBeamsHitOne) {
  frontend::legs::ScanCluster cluster;
  cluster.first_beam = 2;
  cluster.last_beam = 4;
  cluster.points_m.resize(3);
  EXPECT_TRUE(IsLegCluster(cluster, {-1, -1, 0, 0, -1, -1}));
  EXPECT_FALSE(IsLegCluster(cluster, {-1, -1, 0, -1, -1, 3}));
}

TEST(LegDatasetTest, SimulatedScansHoldLabelledLegAndWallClusters) {
  const auto dir = testing::MakeTempDir("leg_dataset");
  testing::WriteTinyPgm(dir);
  std::ofstream(dir / "world.yaml") << testing::TinyWorldYaml();
  auto world = LoadWorld((dir / "world.yaml").string());
  ASSERT_TRUE(world.ok()) << world.error().ToString();
  auto scans = SimulateLabelledScans(world.value(), 0, 3, 5, frontend::legs::ClusterOptions());
  ASSERT_TRUE(scans.ok()) << scans.error().ToString();
  ASSERT_FALSE(scans.value().empty());
  std::size_t legs = 0, others = 0;
  for (const LabelledScan& s : scans.value()) {
    ASSERT_EQ(s.clusters.size(), s.is_leg.size());
    for (std::size_t i = 0; i < s.clusters.size(); ++i) {
      if (s.is_leg[i]) {
        ++legs;
        // A leg, or a person's two legs seen as one, never a wall's length.
        EXPECT_LT((s.clusters[i].points_m.back() - s.clusters[i].points_m.front()).norm(), 0.5);
      } else {
        ++others;
      }
    }
  }
  EXPECT_GT(legs, 10u);
  EXPECT_GT(others, legs);
  EXPECT_FALSE(SimulateLabelledScans(world.value(), 7, 3, 5, frontend::legs::ClusterOptions()).ok());
}

}  // namespace
}  // namespace contextslam::eval
