#include "backend/fused_map.h"

#include <algorithm>

#include "backend/fusion.h"

namespace contextslam::backend {
namespace {

// The scans of the frames 'which' (every frame when null) inserted at their poses of 'trajectory'.
mapping::OccupancyGrid InsertFrames(const std::vector<frontend::SensorFrame>& frames,
                                    const std::vector<frontend::StampedPose>& trajectory,
                                    const std::vector<std::size_t>* which,
                                    const mapping::OccupancyGridOptions& grid_options,
                                    const mapping::ScanInsertionOptions& insertion_options) {
  mapping::OccupancyGrid grid(grid_options);
  const std::size_t count = std::min(frames.size(), trajectory.size());
  const std::size_t jobs = which != nullptr ? which->size() : count;
  for (std::size_t j = 0; j < jobs; ++j) {
    const std::size_t i = which != nullptr ? (*which)[j] : j;
    if (i < count) mapping::InsertScan(trajectory[i].pose, frames[i].scan, insertion_options, &grid);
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
        InsertFrames(frames, trajectory, &keyframe_frames, grid_options, insertion_options);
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
  mapping::MappingResult result{InsertFrames(frames, trajectory, nullptr, grid_options, insertion_options), {}};
  result.trajectory = std::move(trajectory);
  return result;
}

}  // namespace contextslam::backend
