#pragma once

#include <vector>

#include "backend/smooth_scan_refinement.h"
#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/scan_inserter.h"

namespace contextslam::backend {

struct FusedMapOptions {
  SmoothRefinementOptions refinement;
  // Rounds of: align every scan to the map, then rebuild the map from the aligned scans. On Intel
  // one round takes the relation error from 0.042 to 0.031 m, a second adds little (0.031 m,
  // 0.49° -> 0.48°) for a third more backend time.
  int rounds = 1;
};

// The fused occupancy grid: every scan inserted at its pose of 'trajectory' (the optimized one),
// then refined against that map by RefineScansOnMap and inserted again, options.rounds times.
// The result holds the final grid and the refined poses.
mapping::MappingResult BuildFusedMap(const std::vector<frontend::SensorFrame>& frames,
                                     std::vector<frontend::StampedPose> trajectory,
                                     const mapping::OccupancyGridOptions& grid_options,
                                     const mapping::ScanInsertionOptions& insertion_options,
                                     const mapping::ScanMatcherOptions& beams, const FusedMapOptions& options,
                                     std::size_t* refined_scans);

}  // namespace contextslam::backend
