#pragma once

// The seam between the backend and the solver (in the manner of slam_toolbox's ScanSolver):
// nodes and constraints are added and removed one by one, Solve() runs the solver and refuses a
// solution it does not trust, and the corrected estimates are read back from graph().

#include <cstddef>
#include <string>
#include <vector>

#include "backend/graph_optimizer.h"
#include "backend/pose_graph.h"
#include "frontend/input_error.h"

namespace contextslam::backend {

// A handle of one constraint, stable across other constraints' removal.
using ConstraintId = std::size_t;

class GraphSolver {
 public:
  virtual ~GraphSolver() = default;

  virtual void AddPose(const Se2Vertex& pose, bool fixed) = 0;
  virtual void AddLandmark(const XyVertex& landmark) = 0;
  virtual ConstraintId AddConstraint(const Se2Edge& edge) = 0;
  virtual ConstraintId AddConstraint(const Se2XyEdge& edge) = 0;
  // Gives a constraint a new measurement (same kind); a removed or unknown id is ignored.
  virtual void ReplaceConstraint(ConstraintId id, const Se2Edge& edge) = 0;
  // A removed or unknown id is ignored.
  virtual void RemoveConstraint(ConstraintId id) = 0;
  // Optimizes the graph in place; an error when the solver fails or its solution is not
  // usable, and the estimates are then left as they were.
  virtual frontend::Result<OptimizationSummary> Solve(const GraphOptimizerOptions& options) = 0;
  // χ² (eᵀΩe) of each constraint of 'ids' at the current estimates, without the robust loss
  // (0 for an id that is not in the graph).
  virtual std::vector<double> ChiSquared(const std::vector<ConstraintId>& ids) const = 0;
  // The graph with the latest estimates. Mutable so that data association can place new
  // landmark vertices (backend::ContextAssociator).
  virtual PoseGraph& graph() = 0;
  virtual const PoseGraph& graph() const = 0;
};

// The GraphSolver on Ceres (OptimizeGraph: sparse normal Cholesky on SuiteSparse).
class CeresGraphSolver final : public GraphSolver {
 public:
  explicit CeresGraphSolver(std::string name = "graph") : name_(std::move(name)) {}

  void AddPose(const Se2Vertex& pose, bool fixed) override;
  void AddLandmark(const XyVertex& landmark) override;
  ConstraintId AddConstraint(const Se2Edge& edge) override;
  ConstraintId AddConstraint(const Se2XyEdge& edge) override;
  void ReplaceConstraint(ConstraintId id, const Se2Edge& edge) override;
  void RemoveConstraint(ConstraintId id) override;
  frontend::Result<OptimizationSummary> Solve(const GraphOptimizerOptions& options) override;
  std::vector<double> ChiSquared(const std::vector<ConstraintId>& ids) const override;
  PoseGraph& graph() override { return graph_; }
  const PoseGraph& graph() const override { return graph_; }

 private:
  // Where a constraint sits: its kind and position in graph_'s edge list.
  bool Locate(ConstraintId id, bool* landmark, std::size_t* index) const;

  std::string name_;
  PoseGraph graph_;
  std::vector<ConstraintId> pose_edge_ids_;      // per graph_.pose_edges
  std::vector<ConstraintId> landmark_edge_ids_;  // per graph_.landmark_edges
  ConstraintId next_id_ = 0;
};

// OptimizeGraph, with a solution Ceres does not call usable turned into an error naming
// 'graph_name' (the graph is then restored to its state before the solve).
frontend::Result<OptimizationSummary> SolveUsable(const GraphOptimizerOptions& options, const std::string& graph_name,
                                                  PoseGraph* graph);

}  // namespace contextslam::backend
