// The solver seam: constraints added, replaced and removed by id, and solutions that Ceres does
// not call usable turned into errors.
#include "backend/graph_solver.h"

#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// Three poses on a line, 1 m apart, the first fixed; edges "1 m ahead".
CeresGraphSolver Line(ConstraintId* first_edge, ConstraintId* second_edge) {
  CeresGraphSolver solver;
  solver.AddPose({0, 0.0, 0.0, 0.0}, true);
  solver.AddPose({1, 1.3, 0.2, 0.1}, false);
  solver.AddPose({2, 1.7, -0.3, -0.1}, false);
  *first_edge = solver.AddConstraint(Se2Edge{0, 1, 1.0, 0.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});
  *second_edge = solver.AddConstraint(Se2Edge{1, 2, 1.0, 0.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});
  return solver;
}

TEST(GraphSolverTest, SolvesAndReportsEachConstraintsChiSquaredById) {
  ConstraintId a = 0, b = 0;
  CeresGraphSolver solver = Line(&a, &b);
  const std::vector<double> before = solver.ChiSquared({b, a});
  EXPECT_GT(before[0], 1.0);
  EXPECT_GT(before[1], 1.0);
  auto solved = solver.Solve(GraphOptimizerOptions{});
  ASSERT_TRUE(solved) << solved.error().ToString();
  EXPECT_NEAR(solver.graph().poses[2].x_m, 2.0, 1e-6);
  EXPECT_NEAR(solver.graph().poses[2].y_m, 0.0, 1e-6);
  for (const double chi2 : solver.ChiSquared({a, b})) EXPECT_LT(chi2, 1e-10);
}

TEST(GraphSolverTest, ReplacedAndRemovedConstraintsKeepTheOtherIds) {
  ConstraintId a = 0, b = 0;
  CeresGraphSolver solver = Line(&a, &b);
  const ConstraintId landmark = solver.AddConstraint(Se2XyEdge{2, 10, 1.0, 0.0, Eigen::Matrix2d::Identity()});
  solver.AddLandmark({10, 3.0, 0.0});
  solver.ReplaceConstraint(b, Se2Edge{1, 2, 2.0, 0.0, 0.0, 100.0 * Eigen::Matrix3d::Identity()});
  solver.RemoveConstraint(a);
  solver.RemoveConstraint(a);  // a second time: ignored
  EXPECT_EQ(solver.graph().pose_edges.size(), 1u);
  EXPECT_EQ(solver.graph().pose_edges[0].dx_m, 2.0);
  // The id of the landmark edge still finds it after the removal before it.
  EXPECT_EQ(solver.ChiSquared({landmark, a}).back(), 0.0) << "a removed id has no χ²";
  EXPECT_GT(solver.ChiSquared({landmark}).front(), 0.0);
  ASSERT_EQ(solver.graph().landmark_edges.size(), 1u);
  EXPECT_EQ(solver.ChiSquared({landmark}).front(), EdgeChiSquared(solver.graph()).back());
}

TEST(GraphSolverTest, AnUnusableSolutionIsAnErrorAndLeavesTheEstimates) {
  // A pose so far away that the residuals overflow: Ceres cannot evaluate the cost.
  PoseGraph graph;
  graph.poses = {{0, 0.0, 0.0, 0.0}, {1, 1e308, 1e308, 0.0}};
  graph.pose_edges = {{0, 1, 1.0, 0.0, 0.0, 1e10 * Eigen::Matrix3d::Identity()}};
  auto solved = SolveUsable(GraphOptimizerOptions{}, "huge", &graph);
  ASSERT_FALSE(solved);
  EXPECT_NE(solved.error().ToString().find("huge"), std::string::npos) << solved.error().ToString();
  EXPECT_NE(solved.error().ToString().find("not usable"), std::string::npos) << solved.error().ToString();
  EXPECT_EQ(graph.poses[1].x_m, 1e308);
}

TEST(GraphSolverTest, MovingAGraphMovesItsVerticesAndKeepsItsErrors) {
  ConstraintId a = 0, b = 0;
  CeresGraphSolver solver = Line(&a, &b);
  solver.AddLandmark({10, 3.0, 1.0});
  solver.AddConstraint(Se2XyEdge{2, 10, 1.0, 1.0, Eigen::Matrix2d::Identity()});
  const PoseGraph& graph = solver.graph();
  const frontend::Pose2 by(1.0, -2.0, 0.5);
  const PoseGraph moved = MovedGraph(graph, by);
  const frontend::Pose2 p = by.Compose({graph.poses[1].x_m, graph.poses[1].y_m, graph.poses[1].yaw_rad});
  EXPECT_NEAR(moved.poses[1].x_m, p.x_m, 1e-12);
  EXPECT_NEAR(moved.poses[1].y_m, p.y_m, 1e-12);
  EXPECT_NEAR(moved.poses[1].yaw_rad, p.theta_rad, 1e-12);
  const Eigen::Vector2d l = by.TransformPoint({3.0, 1.0});
  EXPECT_NEAR(moved.landmarks[0].x_m, l.x(), 1e-12);
  const std::vector<double> chi2 = EdgeChiSquared(graph), moved_chi2 = EdgeChiSquared(moved);
  for (std::size_t i = 0; i < chi2.size(); ++i) EXPECT_NEAR(moved_chi2[i], chi2[i], 1e-9 * (1.0 + chi2[i]));
}

}  // namespace
}  // namespace contextslam::backend
