#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend/pose_graph.h"
#include "frontend/input_error.h"

namespace contextslam::backend {

// The loss applied to the whitened residual r of every edge marked robust (s = rᵀr, 'scale' = a):
// none ρ(s) = s; Huber ρ(s) = s for s <= a², 2a√s - a² beyond; Cauchy ρ(s) = a² log(1 + s/a²).
enum class RobustLoss { kNone, kHuber, kCauchy };

// "none", "huber" or "cauchy".
const char* RobustLossName(RobustLoss loss);
// The loss of one of those names; nullopt for any other.
std::optional<RobustLoss> ParseRobustLoss(const std::string& name);

struct GraphOptimizerOptions {
  int max_iterations = 100;  // Levenberg-Marquardt iterations at most
  RobustLoss robust_loss = RobustLoss::kNone;
  double robust_scale = 1.0;  // 'a' above, in whitened units (standard deviations)
  // Also estimate each landmark's marginal covariance at the solution (ceres::Covariance).
  bool landmark_covariances = false;
  // Above 0, poses whose id is below this are held where they are and the edges between held
  // vertices left out (a landmark whose every edge goes to a held pose is held too): the solver
  // works on the recent part of the graph only, against the rest (the graph is still read and
  // checked whole). 0: every vertex is free but the fixed ones.
  int hold_poses_below_id = 0;

  // Empty when valid, else "<field> <reason>".
  std::string Validate() const;
};

// What a solve did. Costs are Ceres' ½ Σ ρ(rᵀr).
struct OptimizationSummary {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double time_s = 0.0;
  bool usable = false;  // Ceres' IsSolutionUsable()
  std::string report;   // Ceres' BriefReport()
  // Per landmark vertex id, when asked for and computable (a landmark seen once from one pose
  // is still determined: the pose fixes it in both axes).
  std::map<int, Eigen::Matrix2d> landmark_covariances;
};

// Per edge of 'graph', in the order of graph.pose_edges then graph.landmark_edges: the squared
// Mahalanobis error eᵀΩe (= rᵀr) at the current vertex estimates, without any robust loss.
std::vector<double> EdgeChiSquared(const PoseGraph& graph);
// The same for the pose edges and landmark edges at these positions of graph's lists, in that
// order.
std::vector<double> EdgeChiSquared(const PoseGraph& graph, const std::vector<std::size_t>& pose_edges,
                                   const std::vector<std::size_t>& landmark_edges);

// Optimizes 'graph' in place with Ceres: a RelativePoseResidual per EDGE_SE2, a
// PointInPoseResidual per EDGE_SE2_XY, each pose's yaw on the angle manifold
// (backend/residuals/angle_manifold.h), the fixed vertices held constant, or the first pose
// when none is fixed (the gauge: the graph only constrains relative poses), solved by
// Levenberg-Marquardt with sparse normal Cholesky on SuiteSparse. Yaws come back normalised
// to (-pi, pi]. An invalid graph (see FindGraphProblem) is an error with file 'graph_name'
// and line 0, and leaves 'graph' untouched.
frontend::Result<OptimizationSummary> OptimizeGraph(const GraphOptimizerOptions& options, const std::string& graph_name,
                                                    PoseGraph* graph);

}  // namespace contextslam::backend
