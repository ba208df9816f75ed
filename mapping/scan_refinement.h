#pragma once

#include <vector>

#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/scan_matcher.h"

namespace contextslam::mapping {

struct ScanRefinementOptions {
  bool enabled = true;
  // A refined pose further than this from its starting pose is not trusted (a wrong local
  // optimum); the starting pose is kept.
  double max_shift_m = 0.3;
  double max_turn_rad = 0.15;
  // Frames are refined independently, so in parallel; the result does not depend on this.
  int threads = 1;
};

// Places the scans that the filter did not process (between its updates) better than odometry
// can: each frame's pose in 'result' (the interpolated one) is the start of a scan match against
// the final map 'result.grid', and the match replaces it when it succeeds within the limits.
// 'is_update[i]' marks the frames the filter placed itself, which are left as they are.
// Returns how many poses were refined.
std::size_t RefineScansBetweenUpdates(const std::vector<frontend::SensorFrame>& frames,
                                      const std::vector<bool>& is_update, const ScanMatcher& matcher,
                                      const ScanRefinementOptions& options, MappingResult* result);

}  // namespace contextslam::mapping
