#include "backend/loop_closures.h"

#include "backend/graph_optimizer.h"

namespace contextslam::backend {

const char* LoopClosureKindName(LoopClosureKind kind) { return kind == LoopClosureKind::kScan ? "scan" : "context"; }

void MarkOutliers(const PoseGraph& graph, double chi2_pose, double chi2_landmark, std::vector<LoopClosure>* closures) {
  const std::vector<double> chi2 = EdgeChiSquared(graph);  // pose edges, then landmark edges
  for (LoopClosure& closure : *closures) {
    const bool scan = closure.kind == LoopClosureKind::kScan;
    closure.chi2 = chi2[scan ? closure.edge : graph.pose_edges.size() + closure.edge];
    closure.outlier = closure.chi2 > (scan ? chi2_pose : chi2_landmark);
  }
}

}  // namespace contextslam::backend
