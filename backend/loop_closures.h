#pragma once

// The loop-closure edges of a pose graph, and the marking of those the robust loss let go.

#include <cstddef>
#include <string>
#include <vector>

#include "backend/pose_graph.h"

namespace contextslam::backend {

enum class LoopClosureKind {
  kScan,     // a keyframe's scan matched to an earlier submap (an EDGE_SE2 from the submap's anchor)
  kContext,  // a text landmark read again after an excursion (an EDGE_SE2_XY)
};

// "scan" or "context", as report.json names them.
const char* LoopClosureKindName(LoopClosureKind kind);

struct LoopClosure {
  LoopClosureKind kind = LoopClosureKind::kScan;
  int from_id = 0;       // pose vertex (a submap's anchor, or the observing keyframe)
  int to_id = 0;         // pose vertex (the matched keyframe) or landmark vertex
  std::string text;      // context only
  double score = 0.0;    // scan: the match score; context: the gate's Mahalanobis distance²
  std::size_t edge = 0;  // index in graph.pose_edges (scan) or graph.landmark_edges (context)
  double chi2 = 0.0;     // at the graph's estimates when last marked
  bool outlier = false;
};

// Sets each closure's χ² at 'graph's current estimates (no robust loss) and marks it an outlier
// when that exceeds the threshold of its kind (χ² of 3 degrees of freedom for scan closures, 2
// for context ones): an edge the robust loss let go rather than one the solution agrees with.
void MarkOutliers(const PoseGraph& graph, double chi2_pose, double chi2_landmark, std::vector<LoopClosure>* closures);

}  // namespace contextslam::backend
