#include "backend/loop_closures.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

TEST(LoopClosuresTest, MarksOnlyTheEdgesTheSolutionDisagreesWith) {
  PoseGraph graph;
  graph.poses = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.0, 0.0}};
  graph.landmarks = {{5, 2.0, 1.0}};
  const Eigen::Matrix3d pose_information = 100.0 * Eigen::Matrix3d::Identity();    // σ = 0.1
  graph.pose_edges = {{0, 1, 1.0, 0.0, 0.0, pose_information},                     // agrees
                      {0, 1, 1.5, 0.0, 0.0, pose_information}};                    // 0.5 m off: χ² = 25
  graph.landmark_edges = {{1, 5, 1.0, 1.0, 100.0 * Eigen::Matrix2d::Identity()},   // agrees
                          {0, 5, 2.0, 1.2, 100.0 * Eigen::Matrix2d::Identity()}};  // 0.2 m off: χ² = 4
  std::vector<LoopClosure> closures = {{LoopClosureKind::kScan, 0, 1, "", 0.9, 0},
                                       {LoopClosureKind::kScan, 0, 1, "", 0.8, 1},
                                       {LoopClosureKind::kContext, 1, 5, "EXIT", 1.0, 0},
                                       {LoopClosureKind::kContext, 0, 5, "EXIT", 2.0, 1}};
  MarkOutliers(graph, 11.34, 9.21, &closures);
  EXPECT_NEAR(closures[0].chi2, 0.0, 1e-12);
  EXPECT_FALSE(closures[0].outlier);
  EXPECT_NEAR(closures[1].chi2, 25.0, 1e-9);
  EXPECT_TRUE(closures[1].outlier);
  EXPECT_FALSE(closures[2].outlier);
  EXPECT_NEAR(closures[3].chi2, 4.0, 1e-9);
  EXPECT_FALSE(closures[3].outlier) << "4 is inside the 2-dof threshold";
  MarkOutliers(graph, 11.34, 3.0, &closures);
  EXPECT_TRUE(closures[3].outlier);
  EXPECT_STREQ(LoopClosureKindName(closures[3].kind), "context");
}

}  // namespace
}  // namespace contextslam::backend
