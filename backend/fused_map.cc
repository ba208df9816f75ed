#include "backend/fused_map.h"

#include "backend/fusion.h"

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

mapping::OccupancyGrid InsertKeyframes(const std::vector<frontend::SensorFrame>& frames,
                                       const std::vector<frontend::StampedPose>& trajectory,
                                       const std::vector<std::size_t>& keyframe_frames,
                                       const mapping::OccupancyGridOptions& grid_options,
                                       const mapping::ScanInsertionOptions& insertion_options) {
  mapping::OccupancyGrid grid(grid_options);
  for (std::size_t i : keyframe_frames) {
    if (i < frames.size() && i < trajectory.size()) {
      mapping::InsertScan(trajectory[i].pose, frames[i].scan, insertion_options, &grid);
    }
  }
  return grid;
}

}  // namespace

mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const std::vector<std::size_t>& keyframe_frames,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     std::size_t* refined_scans) {
  std::size_t refined = 0;
  for (int round = 0; options.refinement.enabled && round < options.rounds; ++round) {
    const mapping::OccupancyGrid target =
        InsertKeyframes(frames, trajectory, keyframe_frames, grid_options, insertion_options);
    if (round + 1 == options.rounds) {
      refined = RefineScansOnMap(frames, target, beams, options.refinement, &trajectory);
      break;
    }
    // Only the keyframes make the next target; the frames between follow them.
    const std::vector<frontend::StampedPose> before = trajectory;
    RefineScansOnMap(frames, target, beams, options.refinement, &trajectory, &keyframe_frames);
    std::vector<Se2Vertex> aligned;
    for (std::size_t k = 0; k < keyframe_frames.size(); ++k) {
      const frontend::Pose2& p = trajectory[keyframe_frames[k]].pose;
      aligned.push_back({static_cast<int>(k), p.x_m, p.y_m, p.theta_rad});
    }
    trajectory = InterpolateFromKeyframes(before, keyframe_frames, aligned);
  }
  if (refined_scans != nullptr) *refined_scans = refined;
  mapping::MappingResult result{InsertAll(frames, trajectory, grid_options, insertion_options), {}};
  result.trajectory = std::move(trajectory);
  return result;
}

}  // namespace contextslam::backend
