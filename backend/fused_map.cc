#include "backend/fused_map.h"

namespace contextslam::backend {
namespace {

mapping::OccupancyGrid InsertAll(const std::vector<frontend::SensorFrame>& frames,
                                 const std::vector<frontend::StampedPose>& trajectory,
                                 const mapping::OccupancyGridOptions& grid_options,
                                 const mapping::ScanInsertionOptions& insertion_options) {
  mapping::OccupancyGrid grid(grid_options);
  for (std::size_t i = 0; i < frames.size() && i < trajectory.size(); ++i) {
    mapping::InsertScan(trajectory[i].pose, frames[i].scan, insertion_options, &grid);
  }
  return grid;
}

}  // namespace

mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     std::size_t* refined_scans) {
  mapping::MappingResult result{InsertAll(frames, trajectory, grid_options, insertion_options), {}};
  std::size_t refined = 0;
  for (int round = 0; options.refinement.enabled && round < options.rounds; ++round) {
    refined = RefineScansOnMap(frames, result.grid, beams, options.refinement, &trajectory);
    result.grid = InsertAll(frames, trajectory, grid_options, insertion_options);
  }
  if (refined_scans != nullptr) *refined_scans = refined;
  result.trajectory = std::move(trajectory);
  return result;
}

}  // namespace contextslam::backend
