#pragma once

#include <vector>

#include "backend/smooth_scan_refinement.h"
#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/scan_inserter.h"

namespace contextslam::backend {

struct FusedMapOptions {
  SmoothRefinementOptions refinement;
  // Alignment rounds (see BuildFusedMap); the rounds before the last align only the keyframes,
  // an eighth of the scans. On Intel (from hill-climbed filter poses) one round took the
  // relation error from 0.042 m, 0.70° to 0.027 m, 0.43°, three to 0.0255 m, five to
  // 0.0254 m. From the smooth placement two are as good as three within a millimetre (Intel
  // seeds 0-5: 0.0216 m mean against 0.0213, FR079 0.0382 / 0.0367 m against 0.0375 /
  // 0.0365; simulated worlds within 4 %), and the round saved keeps the backend within a
  // quarter of the mapping time.
  int rounds = 2;
};

// The fused occupancy grid. Scans are aligned by a ScanAligner to the map of the keyframes'
// scans ('keyframe_frames') at their poses of 'trajectory' (the optimized one): the keyframes
// alone in every round but the last, which moves the frames between them along and rebuilds the
// keyframe map; in the last round every scan. Each scan is inserted at its aligned pose as soon as
// it and those before it are aligned (into the next round's keyframe map, or the final grid).
// The keyframes are the poses the graph solved for; a map of them alone is sharper than one of
// every scan (Intel: 0.027 m relation error against 0.031 m), and a scan between keyframes is
// not aligned to its own hits. The result holds the final grid and the aligned poses.
mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const std::vector<std::size_t>& keyframe_frames,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     std::size_t* refined_scans);

}  // namespace contextslam::backend
