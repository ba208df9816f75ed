#include "backend/scan_loop_closure.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace contextslam::backend {
namespace {

// 'pose' scored as the lattice searches score, over the beams that end in known cells.
CorrelativeMatch ScoredOverKnownBeams(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                      const frontend::Pose2& pose, CorrelativeSearchOptions search) {
  search.window_m = 0.0;
  search.window_rad = 0.0;
  return SearchCorrelative(field, points, pose, search);
}

}  // namespace

CorrelativeSearchOptions WindowAfterTravel(const ScanLoopClosureOptions& options, double travel_m) {
  CorrelativeSearchOptions window = options.search;
  const double travel = std::max(0.0, travel_m);
  window.window_m = std::max(window.window_m, std::min(options.max_window_m, options.drift_m_per_m * travel));
  window.window_rad = std::max(window.window_rad, std::min(options.max_window_rad, options.drift_rad_per_m * travel));
  return window;
}

std::optional<ScanClosure> MatchScanToSubmap(Submap& submap, const mapping::PreparedScan& scan,
                                             const frontend::Pose2& initial_in_anchor, double travel_m,
                                             const mapping::ScanMatcher& matcher,
                                             const ScanLoopClosureOptions& options) {
  const LikelihoodField& field = FieldOf(submap);
  frontend::Pose2 start = initial_in_anchor;
  bool widened = false;
  const CorrelativeSearchOptions wide = WindowAfterTravel(options, travel_m);
  if (wide.window_m > options.search.window_m || wide.window_rad > options.search.window_rad) {
    CorrelativeMatch found;
    if (options.wide_branch_and_bound) {
      if (!submap.pyramid) submap.pyramid = std::make_shared<FieldPyramid>(field, options.wide_pyramid_depth);
      GlobalSearchOptions global;
      global.window_m = wide.window_m;
      global.window_rad = wide.window_rad;
      global.angular_step_rad = wide.angular_step_rad;
      global.min_score = 0.5 * options.min_score;  // over every beam: those beyond the submap count 0
      found = SearchBranchAndBound(*submap.pyramid, scan.end_points, initial_in_anchor, global);
      if (found.ok) found = ScoredOverKnownBeams(field, scan.end_points, found.pose, options.search);
    } else {
      if (submap.pooled_field.empty()) submap.pooled_field = field.MaxPooled(options.wide_cells);
      found = SearchWide(field, submap.pooled_field, options.wide_cells, scan.end_points, initial_in_anchor, wide,
                         static_cast<std::size_t>(std::max(1, options.wide_candidates)));
    }
    if (!found.ok || found.score < std::max(options.min_score, options.wide_min_score)) return std::nullopt;
    start = found.pose;
    widened = true;
  }
  const CorrelativeMatch coarse = SearchCorrelative(field, scan.end_points, start, options.search);
  if (!coarse.ok || coarse.score < options.min_score) return std::nullopt;
  // A grid of the hit cells, all the fine match reads, is made only for it: kept as grids, the
  // submaps would hold most of a large map's memory.
  const mapping::ScanMatch fine = matcher.Match(submap.hits.HitGrid(), coarse.pose, scan);
  if (!fine.ok) return ScanClosure{coarse.pose, coarse.score, widened};
  // The fine match must not leave the coarse cell it started in: a longer slide is the hill
  // climbing escaping to another optimum that the exhaustive search already ranked lower.
  const frontend::Pose2 slide = coarse.pose.Between(fine.pose);
  if (std::hypot(slide.x_m, slide.y_m) > options.search.linear_step_m ||
      std::abs(slide.theta_rad) > options.search.angular_step_rad) {
    return ScanClosure{coarse.pose, coarse.score, widened};
  }
  return ScanClosure{fine.pose, coarse.score, widened};
}

std::string ScanLoopClosureOptions::Validate() const {
  if (!(min_travel_m >= 0.0)) return "min_travel_m must not be negative";
  if (!(search_radius_m >= 0.0)) return "search_radius_m must not be negative";
  if (keyframe_stride < 1) return "keyframe_stride must be at least 1";
  if (max_submaps_per_query < 0) return "max_submaps_per_query must not be negative";
  if (max_widened_submaps_per_query < 0) return "max_widened_submaps_per_query must not be negative";
  if (std::string invalid = search.Validate(); !invalid.empty()) return "search." + invalid;
  if (!(drift_m_per_m >= 0.0)) return "drift_m_per_m must not be negative";
  if (!(drift_rad_per_m >= 0.0)) return "drift_rad_per_m must not be negative";
  if (!(max_window_m >= 0.0)) return "max_window_m must not be negative";
  if (!(max_window_rad >= 0.0)) return "max_window_rad must not be negative";
  if (wide_cells < 1) return "wide_cells must be at least 1";
  if (wide_candidates < 1) return "wide_candidates must be at least 1";
  if (wide_pyramid_depth < 0 || wide_pyramid_depth > 12) return "wide_pyramid_depth must be in [0, 12]";
  if (wide_keyframe_stride < 1) return "wide_keyframe_stride must be at least 1";
  if (!(widen_after_m >= 0.0)) return "widen_after_m must not be negative";
  if (!(sigma_xy_m > 0.0)) return "sigma_xy_m must be positive";
  if (!(sigma_yaw_rad > 0.0)) return "sigma_yaw_rad must be positive";
  return "";
}

}  // namespace contextslam::backend
