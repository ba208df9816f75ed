// A four-pose square loop solved with the residuals directly, as in GTSAM's
// examples/Pose2SLAMExample.cpp:
//   1. the truth: corners (0, 0), (2, 0), (2, 2), (0, 2), each turned a quarter further;
//   2. odometry edges 0→1→2→3 and the loop closure 3→0, each "2 m ahead, turn left 90°";
//   3. a perturbed start, the first pose held constant (the gauge);
//   4. solve with sparse Cholesky (SuiteSparse) and compare with the truth.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "backend/residuals/angle_manifold.h"
#include "backend/residuals/normalize_angle.h"
#include "backend/residuals/relative_pose_residual.h"

namespace contextslam::backend {
namespace {

const std::vector<Eigen::Vector3d> kTruth = {
    {0.0, 0.0, 0.0}, {2.0, 0.0, M_PI / 2}, {2.0, 2.0, M_PI}, {0.0, 2.0, -M_PI / 2}};
const Eigen::Vector3d kQuarterTurnStep(2.0, 0.0, M_PI / 2);

struct Edge {
  int from;
  int to;
  Eigen::Vector3d measured;
  double information;  // times the identity
  bool is_loop_closure;
};

// Solves for the poses from 'start' with pose 0 held constant; 'loop_loss' (may be null, owned
// by the problem) robustifies the loop closures.
std::vector<Eigen::Vector3d> Solve(const std::vector<Edge>& edges, std::vector<Eigen::Vector3d> start,
                                   ceres::LossFunction* loop_loss) {
  ceres::Problem problem;  // owns the cost functions, the loss and the manifold
  ceres::Manifold* manifold = PoseManifold::Create();
  for (const Edge& e : edges) {
    problem.AddResidualBlock(RelativePoseResidual::Create(e.measured, e.information * Eigen::Matrix3d::Identity()),
                             e.is_loop_closure ? loop_loss : nullptr, start[e.from].data(), start[e.to].data());
  }
  for (Eigen::Vector3d& pose : start) problem.SetManifold(pose.data(), manifold);
  problem.SetParameterBlockConstant(start[0].data());

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  return start;
}

// The largest position (m) or heading (rad) difference between 'poses' and kTruth.
double MaxError(const std::vector<Eigen::Vector3d>& poses) {
  double worst = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    worst = std::max(worst, (poses[i].head<2>() - kTruth[i].head<2>()).norm());
    worst = std::max(worst, std::abs(NormalizeAngle(poses[i](2) - kTruth[i](2))));
  }
  return worst;
}

std::vector<Edge> SquareEdges(double information) {
  return {{0, 1, kQuarterTurnStep, information, false},
          {1, 2, kQuarterTurnStep, information, false},
          {2, 3, kQuarterTurnStep, information, false},
          {3, 0, kQuarterTurnStep, information, true}};
}

// A start as dead reckoning with drifting odometry gives it: up to 0.3 m and 0.2 rad off,
// pose 2's heading across +pi.
const std::vector<Eigen::Vector3d> kPerturbedStart = {
    {0.0, 0.0, 0.0}, {2.1, 0.15, M_PI / 2 + 0.1}, {2.3, 2.2, -M_PI + 0.15}, {0.2, 2.3, -M_PI / 2 + 0.2}};

TEST(SquareLoopSolveTest, ConvergesToTheTruthFromADriftedStart) {
  ASSERT_GT(MaxError(kPerturbedStart), 0.2);
  const std::vector<Eigen::Vector3d> solution = Solve(SquareEdges(100.0), kPerturbedStart, nullptr);
  EXPECT_LT(MaxError(solution), 1e-3);
  EXPECT_EQ(solution[0], kTruth[0]);  // held constant
}

TEST(SquareLoopSolveTest, LoopClosureCorrectsNoisyOdometry) {
  // Odometry that overestimates each step by 10 cm and each turn by 0.05 rad, and an exact,
  // confident loop closure.
  std::vector<Edge> edges = SquareEdges(100.0);
  for (int i = 0; i < 3; ++i) edges[i].measured += Eigen::Vector3d(0.1, 0.0, 0.05);
  edges[3].information = 1e4;
  std::vector<Eigen::Vector3d> dead_reckoning = {kTruth[0]};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& p = dead_reckoning.back();
    const Eigen::Vector3d& z = edges[i].measured;
    dead_reckoning.push_back({p(0) + std::cos(p(2)) * z(0) - std::sin(p(2)) * z(1),
                              p(1) + std::sin(p(2)) * z(0) + std::cos(p(2)) * z(1), NormalizeAngle(p(2) + z(2))});
  }
  const std::vector<Eigen::Vector3d> solution = Solve(edges, dead_reckoning, nullptr);
  // Pose 0 is held and the closure 3→0 is exact and 100 times more confident than odometry, so
  // pose 3 lands on the truth; poses 1 and 2 keep part of the odometry's length bias, which a
  // single closure cannot tell apart from the truth.
  const double dr_error_3 = std::max((dead_reckoning[3] - kTruth[3]).head<2>().norm(),
                                     std::abs(NormalizeAngle(dead_reckoning[3](2) - kTruth[3](2))));
  ASSERT_GT(dr_error_3, 0.1);
  EXPECT_LT((solution[3] - kTruth[3]).head<2>().norm(), 0.01);
  EXPECT_LT(std::abs(NormalizeAngle(solution[3](2) - kTruth[3](2))), 0.01);
}

TEST(SquareLoopSolveTest, CauchyLossKeepsAWrongLoopClosureFromPullingTheSolution) {
  // A second closure 0→2 claims pose 2 at (1, -3, 0) in pose 0's frame; the truth is (2, 2, pi).
  std::vector<Edge> edges = SquareEdges(100.0);
  edges.push_back({0, 2, {1.0, -3.0, 0.0}, 100.0, true});

  const std::vector<Eigen::Vector3d> robust = Solve(edges, kPerturbedStart, new ceres::CauchyLoss(1.0));
  EXPECT_LT(MaxError(robust), 1e-2);

  const std::vector<Eigen::Vector3d> plain = Solve(edges, kPerturbedStart, nullptr);
  EXPECT_GT(MaxError(plain), 0.5);
}

}  // namespace
}  // namespace contextslam::backend
