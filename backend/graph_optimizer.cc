#include "backend/graph_optimizer.h"

#include <cassert>
#include <map>
#include <set>
#include <unordered_map>

#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "backend/residuals/angle_manifold.h"
#include "backend/residuals/normalize_angle.h"
#include "backend/residuals/point_in_pose_residual.h"
#include "backend/residuals/relative_pose_residual.h"

namespace contextslam::backend {
namespace {

// A new loss for one residual block (the problem takes ownership), or null for none.
ceres::LossFunction* MakeLoss(const GraphOptimizerOptions& options) {
  switch (options.robust_loss) {
    case RobustLoss::kNone:
      return nullptr;
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(options.robust_scale);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(options.robust_scale);
  }
  return nullptr;
}

template <int kResiduals, typename Functor>
double ChiSquared(const Functor& functor, const double* a, const double* b) {
  Eigen::Matrix<double, kResiduals, 1> r;
  functor(a, b, r.data());
  return r.squaredNorm();
}

}  // namespace

const char* RobustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "none";
}

std::optional<RobustLoss> ParseRobustLoss(const std::string& name) {
  for (const RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (name == RobustLossName(loss)) return loss;
  }
  return std::nullopt;
}

std::string GraphOptimizerOptions::Validate() const {
  if (max_iterations < 0) return "max_iterations must not be negative";
  // Far outside this a loss's cost under- or overflows (a scale of 1e-300 gives a NaN cost).
  if (!(robust_scale >= 1e-3 && robust_scale <= 1e3)) return "robust_scale must be in 0.001..1000";
  return "";
}

std::vector<double> EdgeChiSquared(const PoseGraph& graph) {
  std::vector<std::size_t> pose_edges(graph.pose_edges.size()), landmark_edges(graph.landmark_edges.size());
  for (std::size_t i = 0; i < pose_edges.size(); ++i) pose_edges[i] = i;
  for (std::size_t i = 0; i < landmark_edges.size(); ++i) landmark_edges[i] = i;
  return EdgeChiSquared(graph, pose_edges, landmark_edges);
}

std::vector<double> EdgeChiSquared(const PoseGraph& graph, const std::vector<std::size_t>& pose_edges,
                                   const std::vector<std::size_t>& landmark_edges) {
  std::unordered_map<int, const Se2Vertex*> poses;
  std::unordered_map<int, const XyVertex*> landmarks;
  poses.reserve(graph.poses.size());
  landmarks.reserve(graph.landmarks.size());
  for (const Se2Vertex& v : graph.poses) poses.emplace(v.id, &v);
  for (const XyVertex& v : graph.landmarks) landmarks.emplace(v.id, &v);
  auto pose = [&](int id) {
    const Se2Vertex& v = *poses.at(id);
    return Eigen::Vector3d(v.x_m, v.y_m, v.yaw_rad);
  };
  std::vector<double> chi2;
  chi2.reserve(pose_edges.size() + landmark_edges.size());
  for (const std::size_t i : pose_edges) {
    const Se2Edge& e = graph.pose_edges[i];
    const RelativePoseResidual residual({e.dx_m, e.dy_m, e.dyaw_rad}, e.information);
    chi2.push_back(ChiSquared<3>(residual, pose(e.from_id).data(), pose(e.to_id).data()));
  }
  for (const std::size_t i : landmark_edges) {
    const Se2XyEdge& e = graph.landmark_edges[i];
    const PointInPoseResidual residual({e.x_m, e.y_m}, e.information);
    const XyVertex& l = *landmarks.at(e.landmark_id);
    const Eigen::Vector2d landmark(l.x_m, l.y_m);
    chi2.push_back(ChiSquared<2>(residual, pose(e.pose_id).data(), landmark.data()));
  }
  return chi2;
}

frontend::Result<OptimizationSummary> OptimizeGraph(const GraphOptimizerOptions& options, const std::string& graph_name,
                                                    PoseGraph* graph) {
  assert(graph != nullptr);
  if (auto problem = FindGraphProblem(*graph)) return frontend::InputError{graph_name, 0, *problem};
  if (const std::string invalid = options.Validate(); !invalid.empty()) {
    return frontend::InputError{graph_name, 0, invalid};
  }

  // Parameter blocks: [x, y, yaw] per pose and [x, y] per landmark, copied out of the graph into
  // one array in the graph's order. Ceres orders some of its work (ceres::Covariance) by block
  // address, so addresses must not depend on the allocator's state: same input, same output.
  std::vector<double> values;
  values.reserve(3 * graph->poses.size() + 2 * graph->landmarks.size());
  for (const Se2Vertex& v : graph->poses) values.insert(values.end(), {v.x_m, v.y_m, v.yaw_rad});
  for (const XyVertex& v : graph->landmarks) values.insert(values.end(), {v.x_m, v.y_m});
  std::map<int, double*> poses;
  std::map<int, double*> landmarks;
  for (std::size_t i = 0; i < graph->poses.size(); ++i) poses[graph->poses[i].id] = &values[3 * i];
  for (std::size_t i = 0; i < graph->landmarks.size(); ++i) {
    landmarks[graph->landmarks[i].id] = &values[3 * graph->poses.size() + 2 * i];
  }

  // Held poses (hold_poses_below_id), and the landmarks that only held poses see.
  const int hold_below = options.hold_poses_below_id;
  auto held = [&](int pose_id) { return hold_below > 0 && pose_id < hold_below; };
  std::set<int> seen_landmarks;  // by a pose that is not held
  if (hold_below > 0) {
    for (const Se2XyEdge& e : graph->landmark_edges) {
      if (!held(e.pose_id)) seen_landmarks.insert(e.landmark_id);
    }
  }
  auto held_landmark = [&](int landmark_id) { return hold_below > 0 && seen_landmarks.count(landmark_id) == 0; };

  ceres::Problem problem;  // owns the cost functions, losses and the manifold
  for (const Se2Edge& e : graph->pose_edges) {
    if (held(e.from_id) && held(e.to_id)) continue;
    problem.AddResidualBlock(RelativePoseResidual::Create({e.dx_m, e.dy_m, e.dyaw_rad}, e.information),
                             e.robust ? MakeLoss(options) : nullptr, poses.at(e.from_id), poses.at(e.to_id));
  }
  for (const Se2XyEdge& e : graph->landmark_edges) {
    if (held_landmark(e.landmark_id)) continue;
    problem.AddResidualBlock(PointInPoseResidual::Create({e.x_m, e.y_m}, e.information),
                             e.robust ? MakeLoss(options) : nullptr, poses.at(e.pose_id), landmarks.at(e.landmark_id));
  }
  // Vertices without edges still become blocks, so that FIX and the gauge apply to them.
  // The problem owns the manifold only once a block uses it: none is made for a graph of
  // landmarks alone.
  // Held vertices are blocks only where a kept edge reads them, and constant there.
  ceres::Manifold* pose_manifold = nullptr;
  for (auto& [id, pose] : poses) {
    if (held(id) && !problem.HasParameterBlock(pose)) continue;
    if (pose_manifold == nullptr) pose_manifold = PoseManifold::Create();
    problem.AddParameterBlock(pose, 3, pose_manifold);
    if (held(id)) problem.SetParameterBlockConstant(pose);
  }
  for (auto& [id, landmark] : landmarks) {
    if (!held_landmark(id)) problem.AddParameterBlock(landmark, 2);
  }

  for (int id : graph->fixed_ids) {
    if (poses.count(id) && problem.HasParameterBlock(poses.at(id))) problem.SetParameterBlockConstant(poses.at(id));
    if (landmarks.count(id) && problem.HasParameterBlock(landmarks.at(id))) {
      problem.SetParameterBlockConstant(landmarks.at(id));
    }
  }
  if (graph->fixed_ids.empty() && !graph->poses.empty() && !held(graph->poses.front().id)) {
    problem.SetParameterBlockConstant(poses.at(graph->poses.front().id));  // the gauge
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.num_threads = 1;  // same input, same output
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  for (Se2Vertex& v : graph->poses) {
    const double* p = poses.at(v.id);
    v.x_m = p[0];
    v.y_m = p[1];
    v.yaw_rad = NormalizeAngle(p[2]);
  }
  for (XyVertex& v : graph->landmarks) {
    v.x_m = landmarks.at(v.id)[0];
    v.y_m = landmarks.at(v.id)[1];
  }
  OptimizationSummary result;
  if (options.landmark_covariances && summary.IsSolutionUsable() && !landmarks.empty()) {
    ceres::Covariance::Options covariance_options;
    covariance_options.num_threads = 1;
    ceres::Covariance covariance(covariance_options);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (const auto& [id, landmark] : landmarks) {
      if (problem.HasParameterBlock(landmark)) blocks.emplace_back(landmark, landmark);
    }
    if (covariance.Compute(blocks, &problem)) {
      for (const auto& [id, landmark] : landmarks) {
        if (!problem.HasParameterBlock(landmark)) continue;
        Eigen::Matrix<double, 2, 2, Eigen::RowMajor> c;
        if (covariance.GetCovarianceBlock(landmark, landmark, c.data())) {
          result.landmark_covariances[id] = c;
        }
      }
    }
  }
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.time_s = summary.total_time_in_seconds;
  result.usable = summary.IsSolutionUsable();
  result.report = summary.BriefReport();
  return result;
}

}  // namespace contextslam::backend
