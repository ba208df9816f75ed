#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/correlative_matcher.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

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
  // Ceres stops when an iteration lowers the cost by less than this fraction. 1e-3, not Ceres's
  // 1e-6: Intel's 13,000 scans then take 3.8 iterations each, not 7, and 1.5 s, not 2.4, on one
  // thread; relation errors (Intel and FR079, four seeds each) are unchanged to 0.1 mm.
  double function_tolerance = 1e-3;
  // Beams closer in angle than this are thinned out before aligning. Every beam by default: the
  // filter thins beams so that particle weights do not sharpen with a denser laser, but here each
  // pose is a least-squares fit of its own that more beams only make less noisy (FR079's 0.5°
  // laser: rotation error 0.548° with 1° thinning, 0.512° with every beam).
  double min_beam_spacing_rad = 0.0;
  // A refined pose further than this from the pose it started from (its own, a neighbour's, or
  // the recovery's candidate) is not trusted, and that start is not used.
  double max_shift_m = 0.1;
  double max_turn_rad = 0.05;
  // Besides its own pose, a scan may start from where each of this many frames before and after
  // it, with the odometry between them, put it: whichever fits the map best.
  int neighbour_starts = 1;
  // A scan that fits the map poorly even aligned (mean field value of its end points below
  // recovery_below; 0 turns this off) is also searched for around its start with the
  // correlative matcher, aligned from the best candidate too, and placed wherever its alignment
  // fits the map better by more than recovery_margin. These are scans put wrong by more than the
  // alignment may move them: Intel has frames whose own odometry is out of order. Intel fused,
  // seeds 0-5: relation error 0.0221 m, 0.32-0.43° (mean, range), against 0.0237 m,
  // 0.36-0.46° without; FR079 unchanged in translation, 0.45-0.48° against 0.45-0.49°. The
  // window is ±0.2 m, ±0.05 rad in steps of two cells (the alignment from the best of them
  // closes the last cell): one in eight of Intel's alignments recovers, and with one-cell steps
  // and the fit tested before aligning, recoveries took 40 % of the filter's smooth placement.
  double recovery_below = 0.85;
  double recovery_margin = 0.02;
  CorrelativeSearchOptions recovery_search{0.2, 0.05, 0.1, 0.01};
  // Frames are refined independently, in parallel; the result does not depend on this.
  int threads = 1;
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
