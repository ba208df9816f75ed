#include "backend/submaps.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace contextslam::backend {

std::vector<Submap> BuildSubmaps(const std::vector<frontend::SensorFrame>& frames,
                                 const std::vector<frontend::StampedPose>& trajectory,
                                 const std::vector<std::size_t>& keyframes, const SubmapOptions& options,
                                 const mapping::OccupancyGridOptions& grid_options,
                                 const mapping::ScanInsertionOptions& insertion_options) {
  std::vector<Submap> submaps;
  if (keyframes.size() < 2) return submaps;
  const std::size_t span = static_cast<std::size_t>(std::max(1, options.keyframes));
  for (std::size_t first = 0; first + 1 < keyframes.size(); first += span) {
    const std::size_t last = std::min(first + span, keyframes.size() - 1);
    Submap submap;
    submap.first_keyframe = first;
    submap.last_keyframe = last;
    submap.field_sigma_m = options.field_sigma_m;
    submap.occupied_log_odds = options.occupied_log_odds;
    submaps.push_back(std::move(submap));
  }
  auto build = [&](Submap& submap) {
    mapping::OccupancyGrid grid(grid_options);
    const frontend::Pose2 anchor = trajectory[keyframes[submap.first_keyframe]].pose;
    auto insert = [&](std::size_t f) {
      mapping::InsertScan(anchor.Between(trajectory[f].pose), frames[f].scan, insertion_options, &grid);
    };
    if (options.keyframe_scans_only) {
      for (std::size_t k = submap.first_keyframe; k <= submap.last_keyframe; ++k) insert(keyframes[k]);
    } else {
      for (std::size_t f = keyframes[submap.first_keyframe]; f <= keyframes[submap.last_keyframe]; ++f) insert(f);
    }
    submap.hits = mapping::HitCells(grid);
  };
  tbb::task_arena arena(std::max(1, options.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, submaps.size()),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) build(submaps[i]);
                      });
  });
  return submaps;
}

const LikelihoodField& FieldOf(Submap& submap) {
  if (!submap.field)
    submap.field = LikelihoodField(submap.hits.ToGrid(), submap.occupied_log_odds, submap.field_sigma_m);
  return *submap.field;
}

std::string SubmapOptions::Validate() const {
  if (keyframes < 1) return "keyframes must be at least 1";
  if (!(field_sigma_m > 0.0)) return "field_sigma_m must be positive";
  // Below zero, cells seen free would be walls, and submaps keep those only as seen (HitCells).
  if (!(occupied_log_odds >= 0.0)) return "occupied_log_odds must not be negative";
  return "";
}

}  // namespace contextslam::backend
