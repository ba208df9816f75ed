#pragma once

#include <cstddef>
#include <vector>

#include "backend/smooth_scan_refinement.h"
#include "frontend/pose2.h"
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
  // Move the fused map rigidly so that the first scan, as the last round aligns it, lies at the
  // pose the map's frame is defined by: where the filter started (BuildFusedMap's 'start').
  // The graph keeps its first keyframe at the filter's final pose of that scan, which the
  // alignments move again; with every scan re-placed, the map's frame drifts from the start by
  // a few centimetres and a few tenths of a degree, and against ground truth that offset is most
  // of the error. Relative errors do not change. RMSE against ground truth, map seeds 0-3:
  // simulated mixed / loops / grocery-store worlds, route 0 0.080 / 0.278 / 0.019 m and route 1
  // 0.151 / 0.071 / 0.022 m, against 0.106 / 0.324 / 0.033 and 0.168 / 0.219 / 0.040 m unmoved;
  // the store sample (seeds 0-5) 0.027 m against 0.056. Only the aligned first scan says where
  // the frame went: without alignment the map is left where the graph put it.
  bool anchor_to_start = true;
};

// What BuildFusedMap did besides the map.
struct FusedMapReport {
  std::size_t aligned_scans = 0;  // poses the alignment replaced
  bool anchored = false;          // whether the map was moved to the start (anchor_to_start)
  frontend::Pose2 moved_by;       // that rigid motion: a pose p became moved_by ⊕ p
};

// The fused occupancy grid. Scans are aligned by a ScanAligner to the map of the keyframes'
// scans ('keyframe_frames') at their poses of 'trajectory' (the optimized one): the keyframes
// alone in every round but the last, which moves the frames between them along and rebuilds the
// keyframe map; in the last round every scan. Each scan is inserted at its aligned pose as soon as
// it and those before it are aligned (into the next round's keyframe map, or the final grid).
// The keyframes are the poses the graph solved for; a map of them alone is sharper than one of
// every scan (Intel: 0.027 m relation error against 0.031 m), and a scan between keyframes is
// not aligned to its own hits. 'start' is the pose of the first scan in the map's frame (see
// FusedMapOptions::anchor_to_start). The result holds the final grid and the aligned poses.
mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const std::vector<std::size_t>& keyframe_frames,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     const frontend::Pose2& start, FusedMapReport* report);

}  // namespace contextslam::backend
