#include "backend/pose_graph.h"

#include <cmath>
#include <unordered_map>

#include <Eigen/Cholesky>

namespace contextslam::backend {
namespace {

enum class VertexKind { kSe2, kXy };

template <typename Matrix>
bool IsSymmetricPositiveDefinite(const Matrix& m) {
  if (!m.allFinite() || !m.isApprox(m.transpose())) return false;
  return Eigen::LLT<Matrix>(m).info() == Eigen::Success;
}

std::string Name(VertexKind kind) { return kind == VertexKind::kSe2 ? "VERTEX_SE2" : "VERTEX_XY"; }

}  // namespace

std::optional<std::string> FindGraphProblem(const PoseGraph& graph) {
  std::unordered_map<int, VertexKind> kinds;
  kinds.reserve(graph.poses.size() + graph.landmarks.size());
  for (const Se2Vertex& v : graph.poses) {
    if (!kinds.emplace(v.id, VertexKind::kSe2).second) return "duplicate vertex id " + std::to_string(v.id);
    if (!std::isfinite(v.x_m) || !std::isfinite(v.y_m) || !std::isfinite(v.yaw_rad)) {
      return "vertex " + std::to_string(v.id) + " has a non-finite coordinate";
    }
  }
  for (const XyVertex& v : graph.landmarks) {
    if (!kinds.emplace(v.id, VertexKind::kXy).second) return "duplicate vertex id " + std::to_string(v.id);
    if (!std::isfinite(v.x_m) || !std::isfinite(v.y_m)) {
      return "vertex " + std::to_string(v.id) + " has a non-finite coordinate";
    }
  }
  // The edge's name is spelled out only for an error: a large graph is checked at every solve.
  auto check = [&kinds](int id, VertexKind kind, const auto& what) -> std::optional<std::string> {
    const auto it = kinds.find(id);
    if (it == kinds.end()) return what() + " names vertex " + std::to_string(id) + ", which does not exist";
    if (it->second != kind) return what() + " needs vertex " + std::to_string(id) + " to be a " + Name(kind);
    return std::nullopt;
  };
  for (const Se2Edge& e : graph.pose_edges) {
    auto what = [&e] { return "EDGE_SE2 " + std::to_string(e.from_id) + " " + std::to_string(e.to_id); };
    if (auto p = check(e.from_id, VertexKind::kSe2, what)) return p;
    if (auto p = check(e.to_id, VertexKind::kSe2, what)) return p;
    if (e.from_id == e.to_id) return what() + " joins a vertex to itself";
    if (!std::isfinite(e.dx_m) || !std::isfinite(e.dy_m) || !std::isfinite(e.dyaw_rad)) {
      return what() + " has a non-finite measurement";
    }
    if (!IsSymmetricPositiveDefinite(e.information)) return what() + ": information is not positive definite";
  }
  for (const Se2XyEdge& e : graph.landmark_edges) {
    auto what = [&e] { return "EDGE_SE2_XY " + std::to_string(e.pose_id) + " " + std::to_string(e.landmark_id); };
    if (auto p = check(e.pose_id, VertexKind::kSe2, what)) return p;
    if (auto p = check(e.landmark_id, VertexKind::kXy, what)) return p;
    if (!std::isfinite(e.x_m) || !std::isfinite(e.y_m)) return what() + " has a non-finite measurement";
    if (!IsSymmetricPositiveDefinite(e.information)) return what() + ": information is not positive definite";
  }
  for (int id : graph.fixed_ids) {
    if (kinds.count(id) == 0) return "FIX names vertex " + std::to_string(id) + ", which does not exist";
  }
  return std::nullopt;
}

PoseGraph MovedGraph(PoseGraph graph, const frontend::Pose2& by) {
  for (Se2Vertex& v : graph.poses) {
    const frontend::Pose2 moved = by.Compose({v.x_m, v.y_m, v.yaw_rad});
    v.x_m = moved.x_m;
    v.y_m = moved.y_m;
    v.yaw_rad = moved.theta_rad;
  }
  for (XyVertex& v : graph.landmarks) {
    const Eigen::Vector2d moved = by.TransformPoint({v.x_m, v.y_m});
    v.x_m = moved.x();
    v.y_m = moved.y();
  }
  return graph;
}

}  // namespace contextslam::backend
