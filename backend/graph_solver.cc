#include "backend/graph_solver.h"

#include <algorithm>
#include <utility>

namespace contextslam::backend {

frontend::Result<OptimizationSummary> SolveUsable(const GraphOptimizerOptions& options, const std::string& graph_name,
                                                  PoseGraph* graph) {
  const std::vector<Se2Vertex> poses = graph->poses;
  const std::vector<XyVertex> landmarks = graph->landmarks;
  auto solved = OptimizeGraph(options, graph_name, graph);
  if (!solved) return solved.error();
  if (!solved.value().usable) {
    graph->poses = poses;
    graph->landmarks = landmarks;
    return frontend::InputError{graph_name, 0, "the solver's solution is not usable: " + solved.value().report};
  }
  return solved;
}

void CeresGraphSolver::AddPose(const Se2Vertex& pose, bool fixed) {
  graph_.poses.push_back(pose);
  if (fixed) graph_.fixed_ids.insert(pose.id);
}

void CeresGraphSolver::AddLandmark(const XyVertex& landmark) { graph_.landmarks.push_back(landmark); }

ConstraintId CeresGraphSolver::AddConstraint(const Se2Edge& edge) {
  graph_.pose_edges.push_back(edge);
  pose_edge_ids_.push_back(next_id_);
  return next_id_++;
}

ConstraintId CeresGraphSolver::AddConstraint(const Se2XyEdge& edge) {
  graph_.landmark_edges.push_back(edge);
  landmark_edge_ids_.push_back(next_id_);
  return next_id_++;
}

bool CeresGraphSolver::Locate(ConstraintId id, bool* landmark, std::size_t* index) const {
  // Ids grow with the edge lists, so each list is sorted by id.
  for (const bool in_landmarks : {false, true}) {
    const std::vector<ConstraintId>& ids = in_landmarks ? landmark_edge_ids_ : pose_edge_ids_;
    const auto it = std::lower_bound(ids.begin(), ids.end(), id);
    if (it != ids.end() && *it == id) {
      *landmark = in_landmarks;
      *index = static_cast<std::size_t>(it - ids.begin());
      return true;
    }
  }
  return false;
}

void CeresGraphSolver::ReplaceConstraint(ConstraintId id, const Se2Edge& edge) {
  bool landmark = false;
  std::size_t index = 0;
  if (Locate(id, &landmark, &index) && !landmark) graph_.pose_edges[index] = edge;
}

void CeresGraphSolver::RemoveConstraint(ConstraintId id) {
  bool landmark = false;
  std::size_t index = 0;
  if (!Locate(id, &landmark, &index)) return;
  if (landmark) {
    graph_.landmark_edges.erase(graph_.landmark_edges.begin() + static_cast<std::ptrdiff_t>(index));
    landmark_edge_ids_.erase(landmark_edge_ids_.begin() + static_cast<std::ptrdiff_t>(index));
  } else {
    graph_.pose_edges.erase(graph_.pose_edges.begin() + static_cast<std::ptrdiff_t>(index));
    pose_edge_ids_.erase(pose_edge_ids_.begin() + static_cast<std::ptrdiff_t>(index));
  }
}

frontend::Result<OptimizationSummary> CeresGraphSolver::Solve(const GraphOptimizerOptions& options) {
  return SolveUsable(options, name_, &graph_);
}

std::vector<double> CeresGraphSolver::ChiSquared(const std::vector<ConstraintId>& ids) const {
  // Only the edges asked for: a long run's graph is large, and a few are judged at a time.
  std::vector<std::size_t> pose_edges, landmark_edges;
  std::vector<int> where(ids.size(), -1);  // position in the result of EdgeChiSquared, or none
  for (std::size_t i = 0; i < ids.size(); ++i) {
    bool landmark = false;
    std::size_t index = 0;
    if (!Locate(ids[i], &landmark, &index)) continue;
    if (landmark) {
      where[i] = -2 - static_cast<int>(landmark_edges.size());
      landmark_edges.push_back(index);
    } else {
      where[i] = static_cast<int>(pose_edges.size());
      pose_edges.push_back(index);
    }
  }
  const std::vector<double> found = EdgeChiSquared(graph_, pose_edges, landmark_edges);
  std::vector<double> chi2;
  chi2.reserve(ids.size());
  for (const int w : where) {
    if (w == -1) {
      chi2.push_back(0.0);
    } else if (w >= 0) {
      chi2.push_back(found[static_cast<std::size_t>(w)]);
    } else {
      chi2.push_back(found[pose_edges.size() + static_cast<std::size_t>(-2 - w)]);
    }
  }
  return chi2;
}

}  // namespace contextslam::backend
