// The optimizer on small pose graphs built in code.
#include "backend/graph_optimizer.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// Square loop (0,0,0) → (2,0,90°) → (2,2,180°) → (0,2,-90°) → back, every edge "2 m ahead,
// turn left 90°", information 100; a landmark at (1, 1) seen from every pose. The start is
// perturbed by up to 0.3 m and 0.2 rad.
PoseGraph SquareWithLandmark() {
  PoseGraph g;
  g.poses = {
      {0, 0.0, 0.0, 0.0}, {1, 2.2, 0.1, M_PI / 2 + 0.1}, {2, 2.3, 1.8, -M_PI + 0.2}, {3, -0.2, 2.1, -M_PI / 2 - 0.1}};
  g.landmarks = {{10, 1.3, 0.8}};
  for (int i = 0; i < 4; ++i)
    g.pose_edges.push_back({i, (i + 1) % 4, 2.0, 0.0, M_PI / 2, 100.0 * Eigen::Matrix3d::Identity()});
  // The landmark (1, 1) in each pose's frame: (1, 1), (1, 1), (1, 1), (1, 1) by symmetry.
  for (int i = 0; i < 4; ++i) g.landmark_edges.push_back({i, 10, 1.0, 1.0, 50.0 * Eigen::Matrix2d::Identity()});
  return g;
}

TEST(GraphOptimizerTest, SolvesTheSquareWithALandmarkToTheTruth) {
  PoseGraph g = SquareWithLandmark();
  const auto summary = OptimizeGraph(GraphOptimizerOptions{}, "square", &g);
  ASSERT_TRUE(summary.ok()) << summary.error().ToString();
  EXPECT_TRUE(summary.value().usable) << summary.value().report;
  EXPECT_GT(summary.value().initial_cost, 1.0);
  EXPECT_LT(summary.value().final_cost, 1e-12);
  EXPECT_GT(summary.value().iterations, 0);
  const double truth[4][3] = {{0, 0, 0}, {2, 0, M_PI / 2}, {2, 2, M_PI}, {0, 2, -M_PI / 2}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(g.poses[i].x_m, truth[i][0], 1e-6) << "pose " << i;
    EXPECT_NEAR(g.poses[i].y_m, truth[i][1], 1e-6) << "pose " << i;
    EXPECT_NEAR(std::remainder(g.poses[i].yaw_rad - truth[i][2], 2 * M_PI), 0.0, 1e-6) << "pose " << i;
  }
  EXPECT_NEAR(g.landmarks[0].x_m, 1.0, 1e-6);
  EXPECT_NEAR(g.landmarks[0].y_m, 1.0, 1e-6);
}

TEST(GraphOptimizerTest, HoldsTheFixedVertexInsteadOfTheFirst) {
  PoseGraph g = SquareWithLandmark();
  g.fixed_ids = {10};  // the landmark, which sits at (1.3, 0.8) in the start
  ASSERT_TRUE(OptimizeGraph(GraphOptimizerOptions{}, "square", &g).ok());
  EXPECT_EQ(g.landmarks[0].x_m, 1.3);
  EXPECT_EQ(g.landmarks[0].y_m, 0.8);
  // Pose 0 sees the landmark at (1, 1) in its frame; it is no longer at the origin.
  EXPECT_GT(std::hypot(g.poses[0].x_m, g.poses[0].y_m), 0.1);
}

// A chain of six poses, each edge "1 m ahead", the estimates off by 0.1 m and 0.05 rad a pose;
// landmark 20 is seen from poses 0 and 1 only, landmark 21 from poses 2 and 3, 0.5 m to either
// side of the midpoint between them and 1 m to the left.
PoseGraph OffChain() {
  PoseGraph g;
  for (int i = 0; i < 6; ++i) g.poses.push_back({i, 1.0 * i + 0.1 * i, 0.1 * i, 0.05 * i});
  for (int i = 0; i + 1 < 6; ++i)
    g.pose_edges.push_back({i, i + 1, 1.0, 0.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});
  g.landmarks = {{20, 0.5, 1.2}, {21, 3.0, 1.3}};
  g.landmark_edges = {{0, 20, 0.5, 1.0, 50.0 * Eigen::Matrix2d::Identity()},
                      {1, 20, -0.5, 1.0, 50.0 * Eigen::Matrix2d::Identity()},
                      {2, 21, 0.5, 1.0, 50.0 * Eigen::Matrix2d::Identity()},
                      {3, 21, -0.5, 1.0, 50.0 * Eigen::Matrix2d::Identity()}};
  return g;
}

TEST(GraphOptimizerTest, HeldPosesStayAndTheRestSolvesAgainstThem) {
  PoseGraph g = OffChain();
  const PoseGraph before = g;
  GraphOptimizerOptions options;
  options.hold_poses_below_id = 3;
  const auto summary = OptimizeGraph(options, "chain", &g);
  ASSERT_TRUE(summary.ok()) << summary.error().ToString();
  ASSERT_TRUE(summary.value().usable) << summary.value().report;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(g.poses[i].x_m, before.poses[i].x_m) << "held pose " << i;
    EXPECT_EQ(g.poses[i].y_m, before.poses[i].y_m) << "held pose " << i;
    EXPECT_EQ(g.poses[i].yaw_rad, before.poses[i].yaw_rad) << "held pose " << i;
  }
  // Landmark 20 is seen from held poses only: held. Landmark 21 is seen from pose 3 too: free.
  EXPECT_EQ(g.landmarks[0].x_m, 0.5);
  EXPECT_EQ(g.landmarks[0].y_m, 1.2);
  // Poses 3–5 and landmark 21 agree with their edges from the held pose 2 on: every edge but
  // the held ones' is met.
  const Eigen::Vector3d p2(g.poses[2].x_m, g.poses[2].y_m, g.poses[2].yaw_rad);
  EXPECT_NEAR(g.landmarks[1].x_m, p2.x() + 0.5 * std::cos(p2.z()) - std::sin(p2.z()), 1e-5);
  EXPECT_NEAR(g.landmarks[1].y_m, p2.y() + 0.5 * std::sin(p2.z()) + std::cos(p2.z()), 1e-5);
  for (int i = 3; i < 6; ++i) {
    const double d = i - 2.0;
    EXPECT_NEAR(g.poses[i].x_m, p2.x() + d * std::cos(p2.z()), 1e-5) << "pose " << i;
    EXPECT_NEAR(g.poses[i].y_m, p2.y() + d * std::sin(p2.z()), 1e-5) << "pose " << i;
    EXPECT_NEAR(g.poses[i].yaw_rad, p2.z(), 1e-5) << "pose " << i;
  }
  // Without holding, the solve moves the first poses too (pose 0 is the gauge).
  PoseGraph free = OffChain();
  ASSERT_TRUE(OptimizeGraph(GraphOptimizerOptions{}, "chain", &free).ok());
  EXPECT_GT(std::abs(free.poses[2].yaw_rad - before.poses[2].yaw_rad), 0.05);
}

TEST(GraphOptimizerTest, CauchyLossResistsAWrongLoopClosure) {
  PoseGraph g = SquareWithLandmark();
  g.landmarks.clear();
  g.landmark_edges.clear();
  g.pose_edges.push_back({0, 2, 1.0, -3.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});  // truth: (2, 2, pi)
  g.pose_edges.back().robust = true;
  PoseGraph plain = g;
  GraphOptimizerOptions options;
  options.robust_loss = RobustLoss::kCauchy;
  ASSERT_TRUE(OptimizeGraph(options, "square", &g).ok());
  EXPECT_NEAR(g.poses[2].x_m, 2.0, 0.02);
  EXPECT_NEAR(g.poses[2].y_m, 2.0, 0.02);
  ASSERT_TRUE(OptimizeGraph(GraphOptimizerOptions{}, "square", &plain).ok());
  EXPECT_GT(std::hypot(plain.poses[2].x_m - 2.0, plain.poses[2].y_m - 2.0), 0.3);

  // After the robust solve the wrong closure stands out by its error; the odometry edges agree.
  const std::vector<double> chi2 = EdgeChiSquared(g);
  ASSERT_EQ(chi2.size(), g.pose_edges.size());
  EXPECT_GT(chi2.back(), 100.0);
  for (std::size_t i = 0; i + 1 < chi2.size(); ++i) EXPECT_LT(chi2[i], 1.0) << "edge " << i;
}

TEST(GraphOptimizerTest, TheRobustLossAppliesOnlyToEdgesMarkedRobust) {
  PoseGraph g = SquareWithLandmark();
  g.landmarks.clear();
  g.landmark_edges.clear();
  g.pose_edges.push_back({0, 2, 1.0, -3.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});  // not marked
  GraphOptimizerOptions options;
  options.robust_loss = RobustLoss::kCauchy;
  ASSERT_TRUE(OptimizeGraph(options, "square", &g).ok());
  EXPECT_GT(std::hypot(g.poses[2].x_m - 2.0, g.poses[2].y_m - 2.0), 0.3);
}

TEST(GraphOptimizerTest, EdgeChiSquaredIsTheMahalanobisFormOfTheError) {
  PoseGraph g;
  g.poses = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.5, 0.2}};
  Eigen::Matrix3d information;
  information << 4.0, 1.0, 0.0, 1.0, 9.0, 0.5, 0.0, 0.5, 16.0;
  g.pose_edges.push_back({0, 1, 1.1, 0.4, 0.1, information});
  const Eigen::Vector3d e(1.0 - 1.1, 0.5 - 0.4, 0.2 - 0.1);  // pose 0 at the origin: no rotation
  EXPECT_NEAR(EdgeChiSquared(g).at(0), e.dot(information * e), 1e-12);
}

TEST(GraphOptimizerTest, InvalidGraphIsAnErrorAndLeavesItUntouched) {
  PoseGraph g = SquareWithLandmark();
  g.pose_edges.push_back({3, 42, 1.0, 0.0, 0.0, Eigen::Matrix3d::Identity()});
  const auto summary = OptimizeGraph(GraphOptimizerOptions{}, "square", &g);
  ASSERT_FALSE(summary.ok());
  EXPECT_EQ(summary.error().ToString(), "square: EDGE_SE2 3 42 names vertex 42, which does not exist");
  EXPECT_EQ(g.poses[1].x_m, 2.2);
}

// A self-loop would reach Ceres as one parameter block twice (a CHECK that aborts); a robust
// scale far from 1 under- or overflows the cost. Both are errors before the solve.
TEST(GraphOptimizerTest, SelfLoopsAndAbsurdRobustScalesAreErrors) {
  PoseGraph g = SquareWithLandmark();
  g.pose_edges.push_back({2, 2, 0.0, 0.0, 0.0, Eigen::Matrix3d::Identity()});
  const auto self_loop = OptimizeGraph(GraphOptimizerOptions{}, "square", &g);
  ASSERT_FALSE(self_loop.ok());
  EXPECT_EQ(self_loop.error().ToString(), "square: EDGE_SE2 2 2 joins a vertex to itself");
  PoseGraph square = SquareWithLandmark();
  GraphOptimizerOptions tiny;
  tiny.robust_loss = RobustLoss::kCauchy;
  tiny.robust_scale = 1e-300;
  const auto scaled = OptimizeGraph(tiny, "square", &square);
  ASSERT_FALSE(scaled.ok());
  EXPECT_THAT(scaled.error().reason, ::testing::HasSubstr("robust_scale must be in 0.001..1000"));
}

// A graph of landmarks alone has no pose block: nothing may be made for one and left unowned (a
// leak the fuzzer found; the sanitizer build checks it).
TEST(GraphOptimizerTest, AGraphOfLandmarksAloneSolvesTrivially) {
  PoseGraph g;
  g.landmarks.push_back({2, 1.0, 10.0});
  const auto summary = OptimizeGraph(GraphOptimizerOptions{}, "landmarks", &g);
  ASSERT_TRUE(summary.ok()) << summary.error().ToString();
  EXPECT_EQ(g.landmarks[0].x_m, 1.0);
}

}  // namespace
}  // namespace contextslam::backend
