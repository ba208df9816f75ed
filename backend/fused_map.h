#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "backend/map_consistency.h"
#include "backend/smooth_scan_refinement.h"
#include "frontend/pose2.h"
#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/scan_inserter.h"

namespace contextslam::backend {

// The measurements behind these defaults: docs/tuning.md.
struct FusedMapOptions {
  SmoothRefinementOptions refinement;
  // Alignment rounds (see BuildFusedMap); the rounds before the last align only the keyframes,
  // an eighth of the scans; a third round gains under a millimetre for its time.
  int rounds = 2;
  // Move the fused map rigidly so that its aligned first scan lies at 'start' (where the filter
  // started): re-placing every scan drifts the map's frame. Without alignment: left as it is.
  bool anchor_to_start = true;
  // Publish the filter's map instead when the fused map's passes agree less than the filter's
  // (FusedMapIsLessConsistent): the backend must not publish a map worse than its input.
  bool fall_back_to_filter = true;
  // "Less" is a mean misfit above the filter's times this ratio and by this margin: below a
  // centimetre the misfit of 10 cm cells is noise, and either map may win it.
  double fallback_misfit_ratio = 1.5;
  double fallback_misfit_margin_m = 0.01;
  MapConsistencyOptions consistency;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// What BuildFusedMap did besides the map.
struct FusedMapReport {
  std::size_t aligned_scans = 0;  // poses the alignment replaced
  bool anchored = false;          // whether the map was moved to the start (anchor_to_start)
  frontend::Pose2 moved_by;       // that rigid motion: a pose p became moved_by ⊕ p
};

// Whether the fused map's passes agree less with each other than the filter's, by more than
// options' ratio and margin: then the filter's map is published (options.fall_back_to_filter).
bool FusedMapIsLessConsistent(const MapConsistency& filter, const MapConsistency& fused,
                              const FusedMapOptions& options);

// The fused occupancy grid. Scans are aligned by a ScanAligner to the map of the keyframes'
// scans ('keyframe_frames') at their poses of 'trajectory' (the optimized one): the keyframes
// alone in every round but the last, which moves the frames between them along and rebuilds the
// keyframe map; in the last round every scan. Each scan is inserted at its aligned pose as soon as
// it and those before it are aligned (into the next round's keyframe map, or the final grid).
// The keyframes are the poses the graph solved for; a map of them alone is sharper than one of
// every scan, and a scan between keyframes is not aligned to its own hits. 'start' is the pose
// of the first scan in the map's frame (see FusedMapOptions::anchor_to_start). The result holds
// the final grid and the aligned poses.
mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const std::vector<std::size_t>& keyframe_frames,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     const frontend::Pose2& start, FusedMapReport* report);

}  // namespace contextslam::backend
