#pragma once

// Where a keyframe's scan may close a loop: the candidate submaps near its estimated pose, and
// the matching of many keyframes' queries against them at once, in parallel.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <tbb/task_arena.h>

#include "backend/scan_loop_closure.h"
#include "backend/submaps.h"
#include "frontend/pose2.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

// A scan-closure candidate: a submap, and the path its search window grows with.
struct ClosureCandidate {
  std::size_t submap = 0;
  double drift_travel = 0.0;
};

// Keyframe j's current pose estimate.
using KeyframePose = std::function<frontend::Pose2(std::size_t)>;

// The submaps that keyframe k at pose 'query' is matched against, nearest first, at most
// max_submaps_per_query: those that ended at least min_travel_m of path before k and whose
// nearest keyframe lies within search_radius_m (plus what a widened window adds). 'travel' is the
// path length at each keyframe. On keyframes that may widen (every wide_keyframe_stride-th), a
// submap after widen_after_m of drift travel gets a widened window; the drift travel is the
// shortest travel along the graph from k to one of its keyframes ('along', LoopTies::TravelFrom)
// or, when 'along' is empty, the path since the submap.
std::vector<ClosureCandidate> FindClosureCandidates(const std::vector<Submap>& submaps, std::size_t k,
                                                    const frontend::Pose2& query, const std::vector<double>& travel,
                                                    const std::vector<double>& along,
                                                    const ScanLoopClosureOptions& options, const KeyframePose& pose_of);

// Whether keyframe k may get widened searches (FindClosureCandidates).
bool MayWiden(std::size_t k, const ScanLoopClosureOptions& options);

// A keyframe's query: its scan and pose, its candidates and their matches.
struct ClosureQuery {
  mapping::PreparedScan scan;
  frontend::Pose2 pose;
  std::vector<ClosureCandidate> candidates;
  std::vector<std::optional<ScanClosure>> matches;  // per candidate
};

// The scan-closure queries of a run of keyframes, matched ahead of time all at once: until the
// graph is next solved a keyframe's pose is its predecessor's composed with the filter's motion,
// so the queries up to the next solve are known in advance, and matching them together keeps
// every thread busy (a single query's one to three submaps leave threads idle). Drop them when a
// solve moves the poses.
class ClosurePrematcher {
 public:
  ClosurePrematcher(const ScanLoopClosureOptions& options, const mapping::ScanMatcher& matcher, int threads);

  // Queries for keyframes first … last that are query keyframes (every keyframe_stride-th):
  // 'query_of(k)' gives each one's scan, pose and candidates; every match is then computed
  // against 'submaps' (their pooled fields built as the wide searches need), each candidate's
  // anchor placed at 'pose_of(first keyframe)'. Replaces what was prepared before.
  void Prepare(std::size_t first, std::size_t last, const std::function<ClosureQuery(std::size_t)>& query_of,
               const KeyframePose& pose_of, std::vector<Submap>* submaps);
  // Keyframe k's prepared query, or null.
  const ClosureQuery* Get(std::size_t k) const;
  void Drop();

 private:
  ScanLoopClosureOptions options_;
  const mapping::ScanMatcher& matcher_;
  tbb::task_arena arena_;
  std::size_t first_ = 0;                             // the keyframe of queries_[0]
  std::vector<std::optional<ClosureQuery>> queries_;  // keyframes first_ on
};

}  // namespace contextslam::backend
