#include "mapping/scan_refinement.h"

#include <cmath>

namespace contextslam::mapping {

std::size_t RefineScansBetweenUpdates(const std::vector<frontend::SensorFrame>& frames,
                                      const std::vector<bool>& is_update, const ScanMatcher& matcher,
                                      const ScanRefinementOptions& options, MappingResult* result) {
  if (!options.enabled) return 0;
  std::size_t refined = 0;
  for (std::size_t i = 0; i < frames.size() && i < result->trajectory.size(); ++i) {
    if (is_update[i]) continue;
    frontend::Pose2& pose = result->trajectory[i].pose;
    const PreparedScan prepared = PrepareScan(frames[i].scan, matcher.options());
    const ScanMatch match = matcher.Match(result->grid, pose, prepared);
    if (!match.ok) continue;
    const frontend::Pose2 shift = pose.Between(match.pose);
    if (std::hypot(shift.x_m, shift.y_m) > options.max_shift_m ||
        std::abs(shift.theta_rad) > options.max_turn_rad) {
      continue;
    }
    pose = match.pose;
    ++refined;
  }
  return refined;
}

}  // namespace contextslam::mapping
