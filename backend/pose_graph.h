#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "frontend/pose2.h"

namespace contextslam::backend {

// A robot pose (g2o VERTEX_SE2): position and heading in the world frame.
struct Se2Vertex {
  int id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// The vertex as a pose.
inline frontend::Pose2 ToPose(const Se2Vertex& v) { return {v.x_m, v.y_m, v.yaw_rad}; }

// A point landmark (g2o VERTEX_XY) in the world frame.
struct XyVertex {
  int id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
};

// A relative-pose measurement (g2o EDGE_SE2): pose 'to_id' seen from pose 'from_id', i.e.
// from ⊖ to expressed in the frame of 'from_id', with its 3×3 information (inverse
// covariance, order x, y, yaw).
struct Se2Edge {
  int from_id = 0;
  int to_id = 0;
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dyaw_rad = 0.0;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  // Under the optimizer's robust loss (a loop closure that may be wrong). Not part of g2o text.
  bool robust = false;
};

// A landmark seen from a pose (g2o EDGE_SE2_XY): the landmark 'landmark_id' as a point in the
// frame of the pose 'pose_id', with its 2×2 information.
struct Se2XyEdge {
  int pose_id = 0;
  int landmark_id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Identity();
  bool robust = false;  // as for Se2Edge
};

// A 2D pose graph as plain data. Vertex ids are unique across both vertex kinds (as in g2o) and
// stable: edges refer to them, not to positions in the vectors.
struct PoseGraph {
  std::vector<Se2Vertex> poses;
  std::vector<XyVertex> landmarks;
  std::vector<Se2Edge> pose_edges;
  std::vector<Se2XyEdge> landmark_edges;
  std::set<int> fixed_ids;  // vertices held constant (g2o FIX)
};

// Why 'graph' cannot be optimized, or nothing when it can: a duplicate vertex id, an edge or a
// FIX naming a vertex that is absent or of the wrong kind, a non-finite number, or an
// information matrix that is not symmetric positive definite.
std::optional<std::string> FindGraphProblem(const PoseGraph& graph);

// 'graph' moved rigidly by 'by': every pose p becomes by ⊕ p, every landmark by's transform of
// it. Edges are relative and stay as they are; the graph's optimum moves with it.
PoseGraph MovedGraph(PoseGraph graph, const frontend::Pose2& by);

}  // namespace contextslam::backend
