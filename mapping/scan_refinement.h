#pragma once

#include <string>
#include <vector>

#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/scan_matcher.h"

namespace contextslam::mapping {

// The measurements behind these defaults: docs/tuning.md.
struct ScanRefinementOptions {
  bool enabled = true;
  // A refined pose further than this from its starting pose is not trusted (a wrong local
  // optimum); the starting pose is kept.
  double max_shift_m = 0.3;
  double max_turn_rad = 0.15;
  // The matches' linear odometry reliability (see ScanMatcherOptions; 1/m²), in place of the
  // matcher's: it keeps a scan along a corridor near its start, as between updates (see
  // RbpfOptions::tracking_linear_odometry_reliability).
  double linear_odometry_reliability = 10.0;
  // The matches' first steps and halvings, in place of the matcher's: the filter's first steps, as
  // poses between updates can be centimetres off, and one halving finer, as these are the output.
  double linear_step_m = 0.05;
  double angular_step_rad = 0.05;
  int refinements = 5;
  // Frames are refined independently, so in parallel; the result does not depend on this.
  int threads = 1;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Places every scan on the filter's final map: each frame's pose in 'result' is the start of a
// scan match against 'result.grid' (by 'matcher' with the options' odometry reliability and
// step halvings), and the match replaces it when it succeeds within the limits. Frames between
// the filter's updates start from their interpolated poses, which odometry and the
// between-update matches can only approximate; the update frames start from the best
// particle's poses, which are draws from its proposal N(μ, Σ) and so off the map's optimum by
// the proposal's spread. Returns how many poses were refined.
std::size_t RefineScansOnFinalMap(const std::vector<frontend::SensorFrame>& frames, const ScanMatcher& matcher,
                                  const ScanRefinementOptions& options, MappingResult* result);

}  // namespace contextslam::mapping
