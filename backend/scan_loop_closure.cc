#include "backend/scan_loop_closure.h"

#include <cmath>

namespace contextslam::backend {

std::optional<ScanClosure> MatchScanToSubmap(const Submap& submap, const mapping::PreparedScan& scan,
                                             const frontend::Pose2& initial_in_anchor,
                                             const mapping::ScanMatcher& matcher,
                                             const ScanLoopClosureOptions& options) {
  const CorrelativeMatch coarse = SearchCorrelative(submap.field, scan.end_points, initial_in_anchor, options.search);
  if (!coarse.ok || coarse.score < options.min_score) return std::nullopt;
  const mapping::ScanMatch fine = matcher.Match(submap.grid, coarse.pose, scan);
  if (!fine.ok) return ScanClosure{coarse.pose, coarse.score};
  // The fine match must not leave the coarse cell it started in: a longer slide is the hill
  // climbing escaping to another optimum that the exhaustive search already ranked lower.
  const frontend::Pose2 slide = coarse.pose.Between(fine.pose);
  if (std::hypot(slide.x_m, slide.y_m) > options.search.linear_step_m ||
      std::abs(slide.theta_rad) > options.search.angular_step_rad) {
    return ScanClosure{coarse.pose, coarse.score};
  }
  return ScanClosure{fine.pose, coarse.score};
}

}  // namespace contextslam::backend
