#pragma once

#include <string>

#include "backend/pose_graph.h"
#include "frontend/input_error.h"

namespace contextslam::backend {

// g2o text for 2D graphs, one element per line, '#' starting a comment:
//   VERTEX_SE2 id x y theta
//   VERTEX_XY id x y
//   EDGE_SE2 from to dx dy dtheta i11 i12 i13 i22 i23 i33   (upper triangle of the information)
//   EDGE_SE2_XY from to dx dy i11 i12 i22                   (point in the 'from' pose's frame)
//   FIX id
// Every other tag is an error naming it (none is skipped). Errors carry 'file_name' and the
// 1-based line: a malformed or non-finite number, missing or extra fields, a duplicate vertex
// id, an edge or FIX naming a vertex that does not exist (vertices may come after their edges),
// an information matrix that is not positive definite.
frontend::Result<PoseGraph> ParseG2o(const std::string& text, const std::string& file_name);

// ParseG2o on the content of 'path' (plain or gzip-compressed).
frontend::Result<PoseGraph> ReadG2o(const std::string& path);

// 'graph' as g2o text in the layout above: vertices, then edges, then FIX lines, every number
// in its shortest form that reads back to the same double, so ParseG2o(FormatG2o(g)) == g.
std::string FormatG2o(const PoseGraph& graph);

// Writes FormatG2o('graph') to 'path' atomically (a temporary file renamed at the end).
frontend::Result<bool> WriteG2o(const std::string& path, const PoseGraph& graph);

}  // namespace contextslam::backend
