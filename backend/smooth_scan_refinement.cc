#include "backend/smooth_scan_refinement.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "backend/correlative_matcher.h"
#include "backend/likelihood_field.h"
#include "backend/residuals/field_alignment_residual.h"

namespace contextslam::backend {
namespace {

// Pulls the pose towards where it started: w_t (x − x₀), w_t (y − y₀), w_r (θ − θ₀).
struct StartResidual {
  frontend::Pose2 start;
  double translation_weight, rotation_weight;
  template <typename T>
  bool operator()(const T* pose, T* residuals) const {
    residuals[0] = translation_weight * (pose[0] - start.x_m);
    residuals[1] = translation_weight * (pose[1] - start.y_m);
    residuals[2] = rotation_weight * (pose[2] - start.theta_rad);
    return true;
  }
};

// Where world points fall in a field's samples: field cell (x, y) is sample (row y, column x), its
// value at the cell centre, and field cell (0, 0) is the grid cell CellOf(0, 0) says.
FieldPlacement PlacementOf(const LikelihoodField& field) {
  const Eigen::Vector2i origin = field.CellOf(Eigen::Vector2d::Zero());
  return {1.0 / field.resolution(), 0.5 - origin.y(), 0.5 - origin.x()};
}

// Mean field value of the end points 'points' at 'pose'.
double MeanField(const FieldInterpolator& field, const FieldPlacement& placement,
                 const std::vector<Eigen::Vector2d>& points, const frontend::Pose2& pose) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d w = pose.TransformPoint(p);
    double value = 0.0;
    field.Evaluate(w.y() * placement.inverse_resolution - placement.row_origin,
                   w.x() * placement.inverse_resolution - placement.column_origin, &value);
    sum += value;
  }
  return points.empty() ? 0.0 : sum / static_cast<double>(points.size());
}

}  // namespace

// The likelihood field of the grid, unknown cells keeping their values (the alignment reads
// across walls), under bicubic interpolation for the alignment and cell by cell for the
// recovery's search. Built in place, as the interpolator points into the field.
struct ScanAligner::Field {
  Field(const mapping::OccupancyGrid& grid, const SmoothRefinementOptions& options)
      : field(grid, options.occupied_log_odds, options.field_sigma_m, LikelihoodField::Unknown::kUnknownKeepsValue),
        interpolator(field),
        placement(PlacementOf(field)) {}
  LikelihoodField field;
  FieldInterpolator interpolator;
  FieldPlacement placement;
};

ScanAligner::ScanAligner(const mapping::OccupancyGrid& grid, const mapping::ScanMatcherOptions& beams,
                         const SmoothRefinementOptions& options)
    : thinned_(beams), options_(options) {
  thinned_.min_beam_spacing_rad = options.min_beam_spacing_rad;
  if (options.enabled) field_ = std::make_unique<const Field>(grid, options);
}

ScanAligner::~ScanAligner() = default;

bool ScanAligner::usable() const { return field_ != nullptr && !field_->field.empty(); }

std::optional<frontend::Pose2> ScanAligner::Align(const std::vector<frontend::SensorFrame>& frames,
                                                  const std::vector<frontend::StampedPose>& poses,
                                                  std::size_t f) const {
  if (!usable()) return std::nullopt;
  const FieldInterpolator& field = field_->interpolator;
  const FieldPlacement& placement = field_->placement;
  const mapping::PreparedScan scan = mapping::PrepareScan(frames[f].scan, thinned_);
  if (scan.end_points.size() < 10) return std::nullopt;  // too few beams to fix a pose
  // Where to start: the frame's own pose, or where its neighbours' poses and the odometry
  // between them put it, whichever fits the map best. A scan placed wrongly by more than the
  // alignment can move it (a log's frames out of order, a match that slid) is so recovered
  // from its neighbours.
  const std::size_t count = std::min(frames.size(), poses.size());
  frontend::Pose2 start = poses[f].pose;
  double best = MeanField(field, placement, scan.end_points, start);
  const std::size_t reach = static_cast<std::size_t>(std::max(0, options_.neighbour_starts));
  for (std::size_t n = f > reach ? f - reach : 0; n <= f + reach && n < count; ++n) {
    if (n == f) continue;
    const frontend::Pose2 candidate = poses[n].pose.Compose(frames[n].odometry.pose.Between(frames[f].odometry.pose));
    const double score = MeanField(field, placement, scan.end_points, candidate);
    if (score > best) {
      best = score;
      start = candidate;
    }
  }
  auto solve = [&](const frontend::Pose2& from) -> std::optional<frontend::Pose2> {
    double pose[3] = {from.x_m, from.y_m, from.theta_rad};
    ceres::Problem problem;
    problem.AddResidualBlock(FieldAlignmentResidual<>::Create(field, placement, scan.end_points), nullptr, pose);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StartResidual, 3, 3>(
                                 new StartResidual{from, options_.translation_weight, options_.rotation_weight}),
                             nullptr, pose);
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 3 unknowns: the normal equations are tiny
    solver_options.max_num_iterations = options_.max_iterations;
    solver_options.num_threads = 1;
    solver_options.function_tolerance = options_.function_tolerance;
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    const frontend::Pose2 result(pose[0], pose[1], pose[2]);
    const frontend::Pose2 shift = from.Between(result);
    if (!summary.IsSolutionUsable() || std::hypot(shift.x_m, shift.y_m) > options_.max_shift_m ||
        std::abs(shift.theta_rad) > options_.max_turn_rad) {
      return std::nullopt;
    }
    return result;
  };
  std::optional<frontend::Pose2> result = solve(start);
  const double fit = result ? MeanField(field, placement, scan.end_points, *result) : best;
  if (fit < options_.recovery_below) {
    // A poor fit, even aligned: also align from the best pose of an exhaustive search around
    // the start, and keep whichever alignment fits the map better.
    const CorrelativeMatch match = SearchCorrelative(field_->field, scan.end_points, start, options_.recovery_search);
    const std::optional<frontend::Pose2> recovered = match.ok ? solve(match.pose) : std::nullopt;
    if (recovered && MeanField(field, placement, scan.end_points, *recovered) > fit + options_.recovery_margin) {
      result = recovered;
    }
  }
  return result;
}

std::size_t RefineScansOnMap(const std::vector<frontend::SensorFrame>& frames, const mapping::OccupancyGrid& grid,
                             const mapping::ScanMatcherOptions& beams, const SmoothRefinementOptions& options,
                             std::vector<frontend::StampedPose>* trajectory, const std::vector<std::size_t>* which) {
  const ScanAligner aligner(grid, beams, options);
  if (!aligner.usable()) return 0;
  const std::size_t count = std::min(frames.size(), trajectory->size());
  std::vector<char> refined(count, 0);
  const std::vector<frontend::StampedPose> input(trajectory->begin(), trajectory->begin() + count);
  tbb::task_arena arena(std::max(1, options.threads));
  arena.execute([&] {
    const std::size_t jobs = which != nullptr ? which->size() : count;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t j = range.begin(); j != range.end(); ++j) {
        const std::size_t f = which != nullptr ? (*which)[j] : j;
        if (f >= count) continue;
        if (const std::optional<frontend::Pose2> aligned = aligner.Align(frames, input, f)) {
          (*trajectory)[f].pose = *aligned;
          refined[f] = 1;
        }
      }
    });
  });
  return static_cast<std::size_t>(std::count(refined.begin(), refined.end(), 1));
}

std::string SmoothRefinementOptions::Validate() const {
  if (!(field_sigma_m > 0.0)) return "field_sigma_m must be positive";
  if (!(translation_weight >= 0.0)) return "translation_weight must not be negative";
  if (!(rotation_weight >= 0.0)) return "rotation_weight must not be negative";
  if (max_iterations < 0) return "max_iterations must not be negative";
  if (!(function_tolerance > 0.0)) return "function_tolerance must be positive";
  if (!(max_shift_m >= 0.0)) return "max_shift_m must not be negative";
  if (!(max_turn_rad >= 0.0)) return "max_turn_rad must not be negative";
  if (neighbour_starts < 0) return "neighbour_starts must not be negative";
  if (!(recovery_below >= 0.0 && recovery_below <= 1.0)) return "recovery_below must lie in [0, 1]";
  if (!(recovery_margin >= 0.0)) return "recovery_margin must not be negative";
  if (std::string invalid = recovery_search.Validate(); !invalid.empty()) return "recovery_search." + invalid;
  return "";
}

}  // namespace contextslam::backend
