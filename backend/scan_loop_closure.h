#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend/correlative_matcher.h"
#include "backend/submaps.h"
#include "frontend/pose2.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

// The measurements behind these defaults: docs/tuning.md.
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
  // And besides those, at most this many of the farther submaps a widened window reaches, the
  // longest drift travel first.
  int max_widened_submaps_per_query = 0;
  CorrelativeSearchOptions search;
  // The pose of a scan far from a submap may be off by more than the search window. The window
  // then grows by these per metre of travel between the two, up to the maxima, and is searched
  // in two levels first (SearchWide: blocks of 'wide_cells' cells, the best 'wide_candidates' of
  // them searched finely); the submaps searched lie within search_radius_m plus that growth, and
  // a closure it finds that disagrees with the estimate has the graph solved at once. The travel
  // is counted along the graph (drift_through_closures: through earlier scan closures, see
  // LoopTies::TravelFrom), and only from widen_after_m on: drift that large only comes from a
  // long excursion, and counting less keeps the search cheap. 0 per metre: the window never grows.
  double drift_m_per_m = 0.05;
  double drift_rad_per_m = 0.001;
  bool drift_through_closures = true;
  double max_window_m = 3.0;
  double max_window_rad = 0.2;
  int wide_cells = 4;
  int wide_candidates = 256;
  // Search a widened window exactly, by branch and bound over a pyramid of 'wide_pyramid_depth'
  // pooled levels (SearchBranchAndBound), instead of SearchWide's two levels.
  bool wide_branch_and_bound = false;
  int wide_pyramid_depth = 6;
  // A widened window holds more poses that fit by chance: its best must score this much.
  double wide_min_score = 0.75;
  // Widened searches are costly: only at every this many keyframes (sparser, they lose most of
  // their gain).
  int wide_keyframe_stride = 1;
  // Widen only for a travel (as counted above) of at least this much.
  double widen_after_m = 40.0;
  // A match must score this much (mean likelihood field over known beams) to become an edge.
  double min_score = 0.6;
  // Noise of an accepted closure (its information is the inverse square).
  double sigma_xy_m = 0.05;
  double sigma_yaw_rad = 0.01;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A scan matched against a submap: its pose in the submap's anchor frame.
struct ScanClosure {
  frontend::Pose2 pose_in_anchor;
  double score = 0.0;
  bool widened = false;  // found around the best of a widened search
};

// The search window for a scan 'travel_m' along the path from the submap (see drift_m_per_m).
CorrelativeSearchOptions WindowAfterTravel(const ScanLoopClosureOptions& options, double travel_m);

// Correlative search of 'scan' around 'initial_in_anchor' on the submap's likelihood field (when
// 'travel_m' widens the window, around the best of a wide search first), then hill climbing on
// its grid; nothing when the best candidate scores below options.min_score. A wide search builds
// the submap's pooled field if it has none yet.
std::optional<ScanClosure> MatchScanToSubmap(Submap& submap, const mapping::PreparedScan& scan,
                                             const frontend::Pose2& initial_in_anchor, double travel_m,
                                             const mapping::ScanMatcher& matcher,
                                             const ScanLoopClosureOptions& options);

}  // namespace contextslam::backend
