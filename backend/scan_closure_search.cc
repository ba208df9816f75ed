#include "backend/scan_closure_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include <tbb/parallel_for.h>

namespace contextslam::backend {

bool MayWiden(std::size_t k, const ScanLoopClosureOptions& options) {
  // Widened searches cost more: only every wide_keyframe_stride keyframes.
  return k % static_cast<std::size_t>(std::max(1, options.wide_keyframe_stride)) == 0;
}

std::vector<ClosureCandidate> FindClosureCandidates(const std::vector<Submap>& submaps, std::size_t k,
                                                    const frontend::Pose2& query, const std::vector<double>& travel,
                                                    const std::vector<double>& along, const ScanLoopClosureOptions& o,
                                                    const KeyframePose& pose_of) {
  const bool may_widen = MayWiden(k, o);
  std::vector<std::pair<double, ClosureCandidate>> near;  // (distance, candidate)
  for (std::size_t s = 0; s < submaps.size(); ++s) {
    const Submap& submap = submaps[s];
    if (submap.last_keyframe >= k) continue;
    const double since = travel[k] - travel[submap.last_keyframe];
    if (since < o.min_travel_m) continue;
    double drift_travel = 0.0;
    if (may_widen) {
      drift_travel = since;
      for (std::size_t j = submap.first_keyframe; j <= submap.last_keyframe && !along.empty(); ++j) {
        drift_travel = std::min(drift_travel, along[j]);
      }
      if (drift_travel < o.widen_after_m) drift_travel = 0.0;
    }
    const double radius = o.search_radius_m + WindowAfterTravel(o, drift_travel).window_m - o.search.window_m;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = submap.first_keyframe; j <= submap.last_keyframe; ++j) {
      const frontend::Pose2 p = pose_of(j);
      nearest = std::min(nearest, std::hypot(p.x_m - query.x_m, p.y_m - query.y_m));
    }
    if (nearest <= radius) near.push_back({nearest, {s, drift_travel}});
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t nearest_kept =
      std::min(near.size(), static_cast<std::size_t>(std::max(0, o.max_submaps_per_query)));
  std::vector<ClosureCandidate> candidates;
  for (std::size_t i = 0; i < nearest_kept; ++i) candidates.push_back(near[i].second);
  // The nearest submaps are the recent past after a long excursion; a revisit the drift put far
  // off is among the widened ones, the longest drift first.
  std::vector<ClosureCandidate> widened;
  for (std::size_t i = nearest_kept; i < near.size(); ++i) {
    if (near[i].second.drift_travel > 0.0) widened.push_back(near[i].second);
  }
  std::stable_sort(widened.begin(), widened.end(), [](const ClosureCandidate& a, const ClosureCandidate& b) {
    return a.drift_travel > b.drift_travel;
  });
  widened.resize(std::min(widened.size(), static_cast<std::size_t>(std::max(0, o.max_widened_submaps_per_query))));
  candidates.insert(candidates.end(), widened.begin(), widened.end());
  return candidates;
}

ClosurePrematcher::ClosurePrematcher(const ScanLoopClosureOptions& options, const mapping::ScanMatcher& matcher,
                                     int threads)
    : options_(options), matcher_(matcher), arena_(std::max(1, threads)) {}

const ClosureQuery* ClosurePrematcher::Get(std::size_t k) const {
  if (k < first_ || k - first_ >= queries_.size() || !queries_[k - first_]) return nullptr;
  return &*queries_[k - first_];
}

void ClosurePrematcher::Drop() { queries_.clear(); }

void ClosurePrematcher::Prepare(std::size_t first, std::size_t last,
                                const std::function<ClosureQuery(std::size_t)>& query_of, const KeyframePose& pose_of,
                                std::vector<Submap>* submaps) {
  Drop();
  const ScanLoopClosureOptions& o = options_;
  if (first > last) return;
  first_ = first;
  queries_.resize(last - first + 1);
  const std::size_t stride = static_cast<std::size_t>(std::max(1, o.keyframe_stride));
  for (std::size_t k = first; k <= last; ++k) {
    if (k % stride == 0) queries_[k - first] = query_of(k);
  }
  // The fields and pooled fields the searches read are built first, each once.
  std::vector<std::size_t> to_pool;
  std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (query, candidate)
  for (std::size_t q = 0; q < queries_.size(); ++q) {
    if (!queries_[q]) continue;
    ClosureQuery& query = *queries_[q];
    query.matches.resize(query.candidates.size());
    for (std::size_t i = 0; i < query.candidates.size(); ++i) {
      jobs.emplace_back(q, i);
      const ClosureCandidate& c = query.candidates[i];
      const CorrelativeSearchOptions window = WindowAfterTravel(o, c.drift_travel);
      const bool wide = window.window_m > o.search.window_m || window.window_rad > o.search.window_rad;
      const Submap& submap = (*submaps)[c.submap];
      if (wide && (o.wide_branch_and_bound ? !submap.pyramid : submap.pooled_field.empty())) {
        to_pool.push_back(c.submap);
      }
    }
  }
  std::sort(to_pool.begin(), to_pool.end());
  to_pool.erase(std::unique(to_pool.begin(), to_pool.end()), to_pool.end());
  std::vector<std::size_t> to_field;
  for (const auto& [q, i] : jobs) {
    const std::size_t s = queries_[q]->candidates[i].submap;
    if (!(*submaps)[s].field) to_field.push_back(s);
  }
  std::sort(to_field.begin(), to_field.end());
  to_field.erase(std::unique(to_field.begin(), to_field.end()), to_field.end());
  arena_.execute([&] {
    tbb::parallel_for(std::size_t{0}, to_field.size(), [&](std::size_t i) { FieldOf((*submaps)[to_field[i]]); });
    tbb::parallel_for(std::size_t{0}, to_pool.size(), [&](std::size_t i) {
      Submap& submap = (*submaps)[to_pool[i]];
      if (o.wide_branch_and_bound) {
        submap.pyramid = std::make_shared<FieldPyramid>(*submap.field, o.wide_pyramid_depth);
      } else {
        submap.pooled_field = submap.field->MaxPooled(o.wide_cells);
      }
    });
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
      ClosureQuery& query = *queries_[jobs[j].first];
      const ClosureCandidate& c = query.candidates[jobs[j].second];
      Submap& submap = (*submaps)[c.submap];
      const frontend::Pose2 anchor = pose_of(submap.first_keyframe);
      query.matches[jobs[j].second] =
          MatchScanToSubmap(submap, query.scan, anchor.Between(query.pose), c.drift_travel, matcher_, o);
    });
  });
}

}  // namespace contextslam::backend
