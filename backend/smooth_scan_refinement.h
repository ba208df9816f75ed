#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/correlative_matcher.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

// The measurements behind these defaults: docs/tuning.md.
struct SmoothRefinementOptions {
  bool enabled = true;
  // Kernel of the likelihood field the scans are aligned to.
  double field_sigma_m = 0.05;
  double occupied_log_odds = 0.0;
  // Weights of staying at the starting pose, against the mean beam residual (Cartographer's
  // ceres scan matcher has the same three terms).
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  int max_iterations = 10;
  // Ceres stops when an iteration lowers the cost by less than this fraction: 1e-3, not Ceres's
  // 1e-6, takes about half the iterations at no cost in accuracy.
  double function_tolerance = 1e-3;
  // Beams closer in angle than this are thinned out (0: every beam): unlike a particle weight,
  // each pose here is a least-squares fit of its own that more beams only make less noisy.
  double min_beam_spacing_rad = 0.0;
  // A refined pose further than this from the pose it started from (its own, a neighbour's, or
  // the recovery's candidate) is not trusted, and that start is not used.
  double max_shift_m = 0.1;
  double max_turn_rad = 0.05;
  // Besides its own pose, a scan may start from where each of this many frames before and after
  // it, with the odometry between them, put it: whichever fits the map best.
  int neighbour_starts = 1;
  // A scan that fits poorly even aligned (mean field value of its end points below recovery_below;
  // 0: off) is also searched for with the correlative matcher, aligned from the best candidate,
  // and placed there if that fits better by more than recovery_margin: scans put wrong beyond the
  // alignment's reach (frames whose odometry is out of order). The window is searched in steps of
  // two cells, for time; the alignment from the best of them closes the last cell.
  double recovery_below = 0.85;
  double recovery_margin = 0.02;
  CorrelativeSearchOptions recovery_search = [] {
    CorrelativeSearchOptions o;
    o.window_m = 0.2;
    o.window_rad = 0.05;
    o.linear_step_m = 0.1;
    o.angular_step_rad = 0.01;
    return o;
  }();
  // Frames are refined independently, in parallel; the result does not depend on this.
  int threads = 1;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Aligns single scans to one grid, as RefineScansOnMap does (which see). Align may be called
// from many threads at once.
class ScanAligner {
 public:
  ScanAligner(const mapping::OccupancyGrid& grid, const mapping::ScanMatcherOptions& beams,
              const SmoothRefinementOptions& options);
  ~ScanAligner();
  ScanAligner(const ScanAligner&) = delete;
  ScanAligner& operator=(const ScanAligner&) = delete;

  // False when alignment is disabled or the grid holds nothing to align to.
  bool usable() const;
  // Frame f's aligned pose, started from its pose in 'poses' or from where a neighbour's pose
  // and the odometry put it (and, for a poor fit, from the recovery's candidate too); nothing
  // when it has too few beams or every alignment would move beyond the limits.
  std::optional<frontend::Pose2> Align(const std::vector<frontend::SensorFrame>& frames,
                                       const std::vector<frontend::StampedPose>& poses, std::size_t f) const;

 private:
  struct Field;
  std::unique_ptr<const Field> field_;
  mapping::ScanMatcherOptions thinned_;
  SmoothRefinementOptions options_;
};

// Aligns every scan to 'grid' by minimising Σ (1 − F(pose · end point))² with Ceres, F the
// grid's likelihood field under bicubic interpolation: a smooth objective, so the optimum is
// found to well below a cell (the hill-climbing score is piecewise constant there). Only the
// frames listed in 'which' are aligned, or all when it is null. Returns how many poses of
// 'trajectory' were replaced.
std::size_t RefineScansOnMap(const std::vector<frontend::SensorFrame>& frames, const mapping::OccupancyGrid& grid,
                             const mapping::ScanMatcherOptions& beams, const SmoothRefinementOptions& options,
                             std::vector<frontend::StampedPose>* trajectory,
                             const std::vector<std::size_t>* which = nullptr);

}  // namespace contextslam::backend
