#pragma once

// How well the passes of a run agree with each other: the run is cut into time blocks, and each
// block's beam endpoints are compared with the walls each other block saw, wherever that block
// observed the endpoint's cell at all. Two estimates of the same run (the filter's and
// the fused one) see the same scans, so the one whose passes agree better is the more
// consistent map: a wrong loop closure or an unclosed loop lays the walls of one pass across
// another's free space. Moving people disagree with either estimate alike.

#include <cstddef>
#include <string>
#include <vector>

#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/scan_inserter.h"

namespace contextslam::backend {

struct MapConsistencyOptions {
  // Cell size of the comparison.
  double resolution_m = 0.1;
  // Time blocks (consecutive runs of frames, 2..8).
  int blocks = 8;
  // Every scan_stride-th scan and every beam_stride-th beam of it are counted.
  int scan_stride = 1;
  int beam_stride = 2;
  // An endpoint farther than this from the other blocks' walls counts this far: a person or a
  // door is wrong by as much as a misplaced wall, and no more.
  double max_misfit_m = 0.5;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

struct MapConsistency {
  std::size_t comparisons = 0;  // (endpoint, other block that observed its cell) pairs
  double mean_misfit_m = 0.0;   // their mean distance from the endpoint to that block's nearest wall
};

// The scans of 'frames' at the poses of 'trajectory' (one per frame), traced as InsertScan
// traces them ('insertion': usable range, no-return clearing, static weights). Deterministic.
MapConsistency MeasureMapConsistency(const std::vector<frontend::SensorFrame>& frames,
                                     const std::vector<frontend::StampedPose>& trajectory,
                                     const mapping::ScanInsertionOptions& insertion,
                                     const MapConsistencyOptions& options);

}  // namespace contextslam::backend
