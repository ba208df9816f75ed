#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"
#include "frontend/pose2.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_inserter.h"

namespace contextslam::mapping {

// Scan matching of GMapping (Grisetti et al. 2007; OpenSLAM gmapping's ScanMatcher), the x* of
// the paper's Eq. 8: hill climbing on a score that compares each beam's end point with the mean
// hit point of the occupied cells around it. The measurements behind the defaults: docs/tuning.md.
struct ScanMatcherOptions {
  // Cells searched around each end point: (2k+1)² of them.
  int kernel_size = 1;
  // Score term of a beam: exp(-d² / score_sigma), d the distance to the nearest mean hit point.
  double score_sigma = 0.05;
  // Log-likelihood of a beam: -d² / likelihood_sigma, or null_likelihood / likelihood_sigma
  // when no occupied cell is near its end.
  double likelihood_sigma = 0.075;
  double null_likelihood = -0.5;
  // A cell counts as occupied when a beam ended in it and its log-odds are above this.
  double occupied_log_odds = 0.0;
  // First hill-climbing steps, halved after each pass that finds nothing better, 'refinements'
  // times. Four, not GMapping's five (to 3.1 mm): a match only centres the proposal's 1 cm grid.
  double linear_step_m = 0.05;
  double angular_step_rad = 0.05;
  int refinements = 4;
  // GMapping's odometry reliabilities: a candidate's score is multiplied by
  // exp(−linear · d² − angular · Δθ²), d (m) and Δθ (rad) its distance from the match's start,
  // so that where the scan cannot tell (along a corridor) the match stays near its start.
  // 0 (GMapping's default) climbs on the score alone.
  double linear_odometry_reliability = 0.0;
  double angular_odometry_reliability = 0.0;
  // A match whose score is not above this is a failure (the particle then keeps its motion
  // model sample).
  double min_score = 0.0;
  // Beams closer together than this (in angle) are thinned out: neighbouring beams of a dense
  // scan see nearly the same surface and are not independent; counting them all would make the
  // likelihood, and so the particle weights, more peaked the denser the laser.
  double min_beam_spacing_rad = 0.0174;
  // A direction in which the scan's surfaces face less than this (an eigenvalue of its
  // SurfaceNormalSpread, ½ both ways in a room, ~0 along a corridor) is one the scan does not
  // fix: the match keeps its start's position along it, instead of sliding on the score's
  // noise. 0: the climb alone decides.
  double min_surface_spread = 0.02;
  // Beams longer than this are not matched (their end point is too uncertain).
  double max_range_m = 30.0;
  // Beams whose static weight is below this (they hit a moving person) are not matched. Not a
  // setting of its own: Rbpf (and pipeline::LoadSlamConfig) copy ScanInsertionOptions::min_static_weight
  // here, so that the beams matched are the beams inserted.
  double min_static_weight = ScanInsertionOptions{}.min_static_weight;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A scan's usable beam end points, in the robot frame, prepared once for many candidate poses.
struct PreparedScan {
  std::vector<Eigen::Vector2d> end_points;  // robot frame, metres
  std::vector<Eigen::Vector2d> directions;  // unit beam directions, robot frame
  std::size_t beams = 0;
  Eigen::Matrix2d surface_spread = 0.5 * Eigen::Matrix2d::Identity();  // SurfaceNormalSpread, robot frame
};

PreparedScan PrepareScan(const frontend::LaserScan& scan, const ScanMatcherOptions& options);

struct ScanMatch {
  frontend::Pose2 pose;
  double score = 0.0;
  bool ok = false;
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options) : options_(options) {}

  const ScanMatcherOptions& options() const { return options_; }

  // Σ over beams of exp(-d²/score_sigma) for the scan at robot pose 'pose' (world frame).
  double Score(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan) const;

  // log Pr(z | m, pose) of GMapping's observation model, up to a constant.
  double LogLikelihood(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan) const;

  // Hill climbing from 'initial' (world frame) to the pose of best score (times the odometry
  // gain, which is 1 at 'initial'; the score returned includes it), then back to the initial
  // position along any direction the scan does not fix (options' min_surface_spread). With 'parallel_moves'
  // the candidate moves of each step are scored concurrently (in the calling TBB arena); the
  // result is the same, bit for bit, as the choice among the scores stays sequential. Worth it
  // only where nothing else runs in parallel: one move is a few microseconds of work.
  ScanMatch Match(const OccupancyGrid& grid, const frontend::Pose2& initial, const PreparedScan& scan,
                  bool parallel_moves = false) const;

 private:
  double Score(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan,
               std::size_t stride) const;
  // The odometry gain of 'pose' for a match that started at 'start' (see the options).
  double OdometryGain(const frontend::Pose2& pose, const frontend::Pose2& start) const;
  // GMapping's hill climbing from 'initial' with steps *linear_step / *angular_step, halved
  // 'refinements' times (left at their final values), on every 'stride'-th beam, of the score
  // times the odometry gain relative to 'start'; that product at the pose returned goes to
  // *final_score.
  frontend::Pose2 HillClimb(const OccupancyGrid& grid, const frontend::Pose2& start, const frontend::Pose2& initial,
                            const PreparedScan& scan, std::size_t stride, int refinements, bool parallel_moves,
                            double* linear_step, double* angular_step, double* final_score) const;

  // Squared distance from each end point to the nearest occupied mean hit point, or a negative
  // value when none is within the kernel; 'visit(d2)' is called per beam.
  template <typename Visitor>
  void ForEachBeam(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan, std::size_t stride,
                   Visitor&& visit) const;

  ScanMatcherOptions options_;
};

}  // namespace contextslam::mapping
