#include "backend/scan_loop_closure.h"

#include <gtest/gtest.h>

#include "tests/backend/wall_scene.h"

namespace contextslam::backend {
namespace {

TEST(ScanLoopClosureTest, TheWindowGrowsWithTheTravelUpToItsMaximum) {
  ScanLoopClosureOptions options;  // ±0.3 m, ±0.1 rad; at most 3 m, 0.2 rad
  options.drift_m_per_m = 0.02;
  options.drift_rad_per_m = 0.001;
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 5.0).window_m, 0.3);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 5.0).window_rad, 0.1);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 50.0).window_m, 1.0);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 150.0).window_rad, 0.15);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 1000.0).window_m, 3.0);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 1000.0).window_rad, 0.2);
  options.drift_m_per_m = 0.0;
  options.drift_rad_per_m = 0.0;
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 1000.0).window_m, 0.3);
  EXPECT_DOUBLE_EQ(WindowAfterTravel(options, 1000.0).window_rad, 0.1);
}

// A scan of the wall scene placed 0.8 m and 0.12 rad off: out of the plain window's reach, in
// the reach of the one a long travel widens.
struct FarOffScan {
  test::Scene scene = test::MakeScene();
  frontend::Pose2 truth{1.2, 1.0, 0.3};
  frontend::Pose2 start{1.2 - 0.5, 1.0 + 0.6, 0.3 - 0.12};
  mapping::PreparedScan scan;
  mapping::ScanMatcher matcher{mapping::ScanMatcherOptions{}};
  ScanLoopClosureOptions options;

  FarOffScan() {
    scan.end_points = test::PointsFrom(scene, truth);
    options.drift_m_per_m = 0.02;
    options.drift_rad_per_m = 0.001;
  }
  Submap SceneSubmap() const {
    Submap submap;
    submap.hits = mapping::HitCells(scene.grid);
    submap.field = LikelihoodField(scene.grid, 0.0, 0.05);
    return submap;
  }
};

TEST(ScanLoopClosureTest, AScanFarOffIsMatchedOnlyAfterATravelThatWidensTheWindow) {
  const FarOffScan far;
  Submap submap = far.SceneSubmap();
  EXPECT_FALSE(MatchScanToSubmap(submap, far.scan, far.start, 5.0, far.matcher, far.options).has_value());
  EXPECT_TRUE(submap.pooled_field.empty());  // a plain search builds no pooled field

  const std::optional<ScanClosure> closure =
      MatchScanToSubmap(submap, far.scan, far.start, 150.0, far.matcher, far.options);
  ASSERT_TRUE(closure.has_value());
  EXPECT_FALSE(submap.pooled_field.empty());
  EXPECT_NEAR(closure->pose_in_anchor.x_m, far.truth.x_m, 0.03);
  EXPECT_NEAR(closure->pose_in_anchor.y_m, far.truth.y_m, 0.03);
  EXPECT_NEAR(closure->pose_in_anchor.theta_rad, far.truth.theta_rad, 0.01);
  EXPECT_GT(closure->score, far.options.min_score);
  EXPECT_TRUE(closure->widened);
}

// The same far-off scan found by branch and bound over the submap's pyramid: built on the first
// widened search, and the closure the same as the two-level search gives.
TEST(ScanLoopClosureTest, BranchAndBoundFindsTheFarOffScanAsTheTwoLevelSearchDoes) {
  FarOffScan far;
  Submap two_level = far.SceneSubmap();
  const std::optional<ScanClosure> expected =
      MatchScanToSubmap(two_level, far.scan, far.start, 150.0, far.matcher, far.options);
  ASSERT_TRUE(expected.has_value());
  far.options.wide_branch_and_bound = true;
  Submap pyramid = far.SceneSubmap();
  EXPECT_FALSE(MatchScanToSubmap(pyramid, far.scan, far.start, 5.0, far.matcher, far.options).has_value());
  EXPECT_EQ(pyramid.pyramid, nullptr);  // a plain search builds no pyramid
  const std::optional<ScanClosure> closure =
      MatchScanToSubmap(pyramid, far.scan, far.start, 150.0, far.matcher, far.options);
  ASSERT_TRUE(closure.has_value());
  ASSERT_NE(pyramid.pyramid, nullptr);
  EXPECT_EQ(pyramid.pyramid->depth(), far.options.wide_pyramid_depth);
  EXPECT_TRUE(pyramid.pooled_field.empty());
  EXPECT_TRUE(closure->widened);
  EXPECT_NEAR(closure->pose_in_anchor.x_m, expected->pose_in_anchor.x_m, 1e-9);
  EXPECT_NEAR(closure->pose_in_anchor.y_m, expected->pose_in_anchor.y_m, 1e-9);
  EXPECT_NEAR(closure->pose_in_anchor.theta_rad, expected->pose_in_anchor.theta_rad, 1e-9);
}

}  // namespace
}  // namespace contextslam::backend
