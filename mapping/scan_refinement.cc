#include "mapping/scan_refinement.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace contextslam::mapping {

std::size_t RefineScansOnFinalMap(const std::vector<frontend::SensorFrame>& frames, const ScanMatcher& matcher,
                                  const ScanRefinementOptions& options, MappingResult* result) {
  if (!options.enabled) return 0;
  const std::size_t count = std::min(frames.size(), result->trajectory.size());
  std::vector<char> refined(count, 0);
  ScanMatcherOptions matcher_options = matcher.options();
  matcher_options.linear_odometry_reliability = options.linear_odometry_reliability;
  matcher_options.linear_step_m = options.linear_step_m;
  matcher_options.angular_step_rad = options.angular_step_rad;
  matcher_options.refinements = options.refinements;
  const ScanMatcher refining(matcher_options);
  auto refine = [&](std::size_t i) {
    frontend::Pose2& pose = result->trajectory[i].pose;
    const PreparedScan prepared = PrepareScan(frames[i].scan, matcher_options);
    const ScanMatch match = refining.Match(result->grid, pose, prepared);
    if (!match.ok) return;
    const frontend::Pose2 shift = pose.Between(match.pose);
    if (std::hypot(shift.x_m, shift.y_m) > options.max_shift_m || std::abs(shift.theta_rad) > options.max_turn_rad) {
      return;
    }
    pose = match.pose;
    refined[i] = 1;
  };
  tbb::task_arena arena(std::max(1, options.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) refine(i);
    });
  });
  return static_cast<std::size_t>(std::count(refined.begin(), refined.end(), 1));
}

std::string ScanRefinementOptions::Validate() const {
  if (!(linear_step_m > 0.0)) return "linear_step_m must be positive";
  if (!(angular_step_rad > 0.0)) return "angular_step_rad must be positive";
  if (refinements < 0) return "refinements must not be negative";
  if (!(linear_odometry_reliability >= 0.0)) return "linear_odometry_reliability must not be negative";
  return "";
}

}  // namespace contextslam::mapping
