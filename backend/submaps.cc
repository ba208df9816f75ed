#include "backend/submaps.h"

#include <algorithm>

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
    mapping::OccupancyGrid grid(grid_options);
    const frontend::Pose2 anchor = trajectory[keyframes[first]].pose;
    for (std::size_t f = keyframes[first]; f <= keyframes[last]; ++f) {
      mapping::InsertScan(anchor.Between(trajectory[f].pose), frames[f].scan, insertion_options, &grid);
    }
    LikelihoodField field(grid, options.occupied_log_odds, options.field_sigma_m);
    submaps.push_back({first, last, std::move(grid), std::move(field)});
  }
  return submaps;
}

}  // namespace contextslam::backend
