#include "backend/cross_check.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace contextslam::backend {

const char* CrossCheckVerdictName(CrossCheckVerdict verdict) {
  return verdict == CrossCheckVerdict::kAgree ? "agree" : "disagree";
}

CrossCheck CompareTrajectories(const std::vector<frontend::Pose2>& filter, const std::vector<frontend::Pose2>& graph,
                               const CrossCheckOptions& options) {
  assert(filter.size() == graph.size());
  CrossCheck check;
  for (std::size_t i = 0; i < filter.size(); ++i) {
    const double translation = std::hypot(graph[i].x_m - filter[i].x_m, graph[i].y_m - filter[i].y_m);
    const double rotation = std::abs(frontend::NormalizeAngle(graph[i].theta_rad - filter[i].theta_rad));
    check.mean_translation_m += translation;
    check.mean_rotation_rad += rotation;
    check.max_translation_m = std::max(check.max_translation_m, translation);
    check.max_rotation_rad = std::max(check.max_rotation_rad, rotation);
    if (translation > options.max_translation_m || rotation > options.max_rotation_rad) {
      check.disagreeing_keyframes.push_back(i);
    }
  }
  if (!filter.empty()) {
    check.mean_translation_m /= static_cast<double>(filter.size());
    check.mean_rotation_rad /= static_cast<double>(filter.size());
  }
  check.verdict = check.disagreeing_keyframes.empty() ? CrossCheckVerdict::kAgree : CrossCheckVerdict::kDisagree;
  return check;
}

}  // namespace contextslam::backend
