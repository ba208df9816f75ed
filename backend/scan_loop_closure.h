#pragma once

#include <optional>
#include <vector>

#include "backend/correlative_matcher.h"
#include "backend/submaps.h"
#include "frontend/pose2.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

struct ScanLoopClosureOptions {
  bool enabled = true;
  // Only submaps whose last keyframe lies this far back along the path are loop candidates
  // (closer ones are the recent past the relative-pose edges already hold).
  double min_travel_m = 5.0;
  // A submap is searched when one of its keyframes is estimated this close to the query.
  double search_radius_m = 2.0;
  // Query every this many keyframes, against at most this many submaps (the nearest).
  int keyframe_stride = 2;
  int max_submaps_per_query = 3;
  CorrelativeSearchOptions search;
  // A match must score this much (mean likelihood field over known beams) to become an edge.
  double min_score = 0.6;
  // Noise of an accepted closure (its information is the inverse square).
  double sigma_xy_m = 0.05;
  double sigma_yaw_rad = 0.01;
};

// A scan matched against a submap: its pose in the submap's anchor frame.
struct ScanClosure {
  frontend::Pose2 pose_in_anchor;
  double score = 0.0;
};

// Correlative search of 'scan' around 'initial_in_anchor' on the submap's likelihood field, then
// hill climbing on its grid; nothing when the best candidate scores below options.min_score.
std::optional<ScanClosure> MatchScanToSubmap(const Submap& submap, const mapping::PreparedScan& scan,
                                             const frontend::Pose2& initial_in_anchor,
                                             const mapping::ScanMatcher& matcher,
                                             const ScanLoopClosureOptions& options);

}  // namespace contextslam::backend
