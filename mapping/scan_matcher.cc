#include "mapping/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <tbb/parallel_invoke.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "mapping/non_positive_exp.h"
#include "mapping/scan_degeneracy.h"

namespace contextslam::mapping {

PreparedScan PrepareScan(const frontend::LaserScan& scan, const ScanMatcherOptions& options) {
  PreparedScan prepared;
  const double spacing = std::abs(scan.angle_increment_rad);
  const auto stride = static_cast<std::size_t>(
      spacing > 0.0 ? std::max(1.0, std::ceil(options.min_beam_spacing_rad / spacing - 1e-9)) : 1.0);
  for (std::size_t i = 0; i < scan.size(); i += stride) {
    if (!scan.IsValid(i) || scan.IsNoReturn(i) || scan.ranges_m[i] > options.max_range_m) continue;
    if (scan.StaticWeight(i) < options.min_static_weight) continue;
    const double angle = scan.laser_offset.theta_rad + scan.BeamAngle(i);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    prepared.directions.push_back(direction);
    prepared.end_points.push_back(scan.laser_offset.Translation() + scan.ranges_m[i] * direction);
  }
  prepared.beams = prepared.end_points.size();
  prepared.surface_spread = SurfaceNormalSpread(prepared.end_points);
  return prepared;
}

namespace {

// floor() for values well inside int's range, without the libm call.
inline int FastFloor(double v) {
  const int i = static_cast<int>(v);
  return i - (v < i);
}

}  // namespace

template <typename Visitor>
void ScanMatcher::ForEachBeam(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan,
                              std::size_t stride, Visitor&& visit) const {
  // Everything below is in cell units (metres / resolution): cell (i, j) spans [i, i+1).
  const double inverse_resolution = 1.0 / grid.resolution();
  const double c = std::cos(pose.theta_rad) * inverse_resolution;
  const double s = std::sin(pose.theta_rad) * inverse_resolution;
  const double px = pose.x_m * inverse_resolution, py = pose.y_m * inverse_resolution;
  // The cell just before the end point, along the beam, must not be occupied: it keeps the
  // matcher from snapping to the far side of a thin wall (GMapping's free-cell test).
  const double free_step = std::sqrt(2.0);
  const double offset_unit = 1.0 / GridCell::kHitOffsetScale;
  const double resolution_squared = grid.resolution() * grid.resolution();
  const int k = options_.kernel_size;
  const auto occupied = static_cast<float>(options_.occupied_log_odds);
  constexpr int kTile = OccupancyGrid::kTileSize;
  const int reach = k + 2;  // kernel plus the free cell, at most 2 cells back
  // The grid's hit bits are exactly the candidates (hit, log-odds above 'occupied') when the
  // threshold is theirs, zero.
  const bool use_hit_bits = options_.occupied_log_odds == 0.0;
  const std::uint64_t kernel_bits = (std::uint64_t{1} << (2 * k + 1)) - 1;
  for (std::size_t b = 0; b < scan.beams; b += stride) {
    const Eigen::Vector2d& p = scan.end_points[b];
    const Eigen::Vector2d& d = scan.directions[b];
    const double hx = px + c * p.x() - s * p.y(), hy = py + s * p.x() + c * p.y();
    const double dx_unit = (c * d.x() - s * d.y()) * grid.resolution();
    const double dy_unit = (s * d.x() + c * d.y()) * grid.resolution();
    const CellIndex hit_cell{FastFloor(hx), FastFloor(hy)};
    const int fx = FastFloor(hx - free_step * dx_unit) - hit_cell.x;
    const int fy = FastFloor(hy - free_step * dy_unit) - hit_cell.y;
    double best = std::numeric_limits<double>::infinity();
    // A candidate's squared distance, in cells, from the end point to its mean hit point.
    auto consider = [&](int cx, int cy, const GridCell& content) {
      const double ex = hx - (cx + 0.5 + content.hit_dx * offset_unit);
      const double ey = hy - (cy + 0.5 + content.hit_dy * offset_unit);
      const double d2 = ex * ex + ey * ey;
      if (d2 < best) best = d2;
    };
    // Occupied, as GMapping reads it: hit, and above the threshold (a cell no beam ended in is
    // never occupied, whatever its log-odds).
    auto is_occupied = [&](const GridCell& content) { return content.hits != 0 && content.log_odds > occupied; };
    if (use_hit_bits) {
      // The hit bits are the occupied cells: the candidates of a kernel row are its bits whose
      // free cell's bit is clear. They are visited rows up, then bits right, as in the
      // cell-by-cell loop below, so ties resolve the same way.
      const int ox = OccupancyGrid::OffsetInTile(hit_cell.x), oy = OccupancyGrid::OffsetInTile(hit_cell.y);
      if (ox >= reach && oy >= reach && ox < kTile - reach && oy < kTile - reach) {
        // Kernel and free cells all inside one tile: read straight from its arrays.
        const OccupancyGrid::Tile* tile =
            grid.FindTile(OccupancyGrid::TileOf(hit_cell.x), OccupancyGrid::TileOf(hit_cell.y));
        for (int dy = -k; tile != nullptr && dy <= k; ++dy) {
          const std::uint64_t occupied_bits = tile->hit_and_positive_rows[oy + dy] >> (ox - k);
          const std::uint64_t blocked_bits = tile->hit_and_positive_rows[oy + dy + fy] >> (ox - k + fx);
          std::uint64_t bits = occupied_bits & ~blocked_bits & kernel_bits;
          const GridCell* row = tile->cells.data() + (oy + dy) * kTile + ox;
          while (bits != 0) {
            const int dx = __builtin_ctzll(bits) - k;
            bits &= bits - 1;
            consider(hit_cell.x + dx, hit_cell.y + dy, row[dx]);
          }
        }
      } else {
        // Near a tile's edge (a fifth of the beams): the same masks, from up to two tiles a row.
        for (int dy = -k; dy <= k; ++dy) {
          const int y = hit_cell.y + dy;
          const std::uint64_t occupied_bits = grid.HitBitsFrom(hit_cell.x - k, y);
          const std::uint64_t blocked_bits = grid.HitBitsFrom(hit_cell.x - k + fx, y + fy);
          std::uint64_t bits = occupied_bits & ~blocked_bits & kernel_bits;
          while (bits != 0) {
            const int x = hit_cell.x + __builtin_ctzll(bits) - k;
            bits &= bits - 1;
            consider(x, y, grid.Cell({x, y}));
          }
        }
      }
    } else {
      for (int dy = -k; dy <= k; ++dy) {
        for (int dx = -k; dx <= k; ++dx) {
          const CellIndex cell{hit_cell.x + dx, hit_cell.y + dy};
          const GridCell& content = grid.Cell(cell);
          if (!is_occupied(content) || is_occupied(grid.Cell({cell.x + fx, cell.y + fy}))) continue;
          consider(cell.x, cell.y, content);
        }
      }
    }
    visit(std::isfinite(best) ? best * resolution_squared : -1.0);
  }
}

double ScanMatcher::Score(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan) const {
  return Score(grid, pose, scan, 1);
}

double ScanMatcher::Score(const OccupancyGrid& grid, const frontend::Pose2& pose, const PreparedScan& scan,
                          std::size_t stride) const {
  static const NonPositiveExp exp_of;
  double score = 0.0;
  const double inverse_sigma = 1.0 / options_.score_sigma;
  ForEachBeam(grid, pose, scan, stride, [&](double d2) {
    if (d2 >= 0.0) score += exp_of(-d2 * inverse_sigma);
  });
  return score;
}

double ScanMatcher::LogLikelihood(const OccupancyGrid& grid, const frontend::Pose2& pose,
                                  const PreparedScan& scan) const {
  double log_likelihood = 0.0;
  const double no_hit = options_.null_likelihood / options_.likelihood_sigma;
  const double inverse_sigma = 1.0 / options_.likelihood_sigma;
  ForEachBeam(grid, pose, scan, 1, [&](double d2) { log_likelihood += d2 >= 0.0 ? -d2 * inverse_sigma : no_hit; });
  return log_likelihood;
}

ScanMatch ScanMatcher::Match(const OccupancyGrid& grid, const frontend::Pose2& initial, const PreparedScan& scan,
                             bool parallel_moves) const {
  double linear = options_.linear_step_m;
  double angular = options_.angular_step_rad;
  double score = 0.0;
  // The climb sees every beam: its final score is the pose's full score (times its gain).
  frontend::Pose2 pose =
      HillClimb(grid, initial, initial, scan, 1, options_.refinements, parallel_moves, &linear, &angular, &score);
  if (options_.min_surface_spread > 0.0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(scan.surface_spread);
    if (spread.eigenvalues()(0) < options_.min_surface_spread) {
      // The unfixed direction in the world frame, and the climb's move along it taken back.
      const Eigen::Vector2d along = Eigen::Rotation2Dd(pose.theta_rad) * spread.eigenvectors().col(0);
      const Eigen::Vector2d moved = pose.Translation() - initial.Translation();
      const Eigen::Vector2d kept = pose.Translation() - along.dot(moved) * along;
      pose = {kept.x(), kept.y(), pose.theta_rad};
      score = Score(grid, pose, scan, 1) * OdometryGain(pose, initial);
    }
  }
  return {pose, score, score > options_.min_score};
}

double ScanMatcher::OdometryGain(const frontend::Pose2& pose, const frontend::Pose2& start) const {
  if (options_.linear_odometry_reliability == 0.0 && options_.angular_odometry_reliability == 0.0) return 1.0;
  const double dx = pose.x_m - start.x_m, dy = pose.y_m - start.y_m;
  const double turn = frontend::NormalizeAngle(pose.theta_rad - start.theta_rad);
  return std::exp(-options_.linear_odometry_reliability * (dx * dx + dy * dy) -
                  options_.angular_odometry_reliability * turn * turn);
}

frontend::Pose2 ScanMatcher::HillClimb(const OccupancyGrid& grid, const frontend::Pose2& start,
                                       const frontend::Pose2& initial, const PreparedScan& scan, std::size_t stride,
                                       int refinements, bool parallel_moves, double* linear_step, double* angular_step,
                                       double* final_score) const {
  frontend::Pose2 current = initial;
  double current_score = Score(grid, current, scan, stride) * OdometryGain(current, start);
  double& linear = *linear_step;
  double& angular = *angular_step;
  int refinement = 0;
  double best_score = -1.0;
  // The move that would undo the last accepted one: its pose scored best_score, lower than the
  // current score, so while the step is unchanged it cannot win and is not evaluated.
  int undo_move = -1;
  // GMapping's optimize(): try the six axis moves, keep the best; when none improves, halve the
  // steps, until 'refinements' halvings found nothing.
  do {
    if (best_score >= current_score) {
      ++refinement;
      linear *= 0.5;
      angular *= 0.5;
      undo_move = -1;
    }
    best_score = current_score;
    frontend::Pose2 best_pose = current;
    int accepted = -1;
    const frontend::Pose2 moves[6] = {
        {current.x_m + linear, current.y_m, current.theta_rad},
        {current.x_m - linear, current.y_m, current.theta_rad},
        {current.x_m, current.y_m + linear, current.theta_rad},
        {current.x_m, current.y_m - linear, current.theta_rad},
        {current.x_m, current.y_m, current.theta_rad + angular},
        {current.x_m, current.y_m, current.theta_rad - angular},
    };
    double scores[6];
    auto evaluate = [&](int first) {
      for (int m = first; m < 6; m += 2) {
        scores[m] = m == undo_move ? -1.0 : Score(grid, moves[m], scan, stride) * OdometryGain(moves[m], start);
      }
    };
    if (parallel_moves) {
      // Opposite moves go to different tasks, so the skipped undo move leaves them balanced.
      tbb::parallel_invoke([&] { evaluate(0); }, [&] { evaluate(1); });
    } else {
      evaluate(0);
      evaluate(1);
    }
    for (int m = 0; m < 6; ++m) {
      if (scores[m] > current_score) {
        current_score = scores[m];
        best_pose = moves[m];
        accepted = m;
      }
    }
    if (accepted >= 0) undo_move = accepted ^ 1;  // moves come in opposite pairs
    current = best_pose;
  } while (current_score > best_score || refinement < refinements);
  *final_score = current_score;
  return current;
}

std::string ScanMatcherOptions::Validate() const {
  if (kernel_size < 0 || kernel_size > 5) return "kernel_size must be in 0..5";
  if (!(score_sigma > 0.0)) return "score_sigma must be positive";
  if (!(likelihood_sigma > 0.0)) return "likelihood_sigma must be positive";
  if (!(linear_step_m > 0.0)) return "linear_step_m must be positive";
  if (!(angular_step_rad > 0.0)) return "angular_step_rad must be positive";
  if (refinements < 0) return "refinements must not be negative";
  if (min_beam_spacing_rad < 0.0) return "min_beam_spacing_rad must not be negative";
  if (!(linear_odometry_reliability >= 0.0)) return "linear_odometry_reliability must not be negative";
  if (!(angular_odometry_reliability >= 0.0)) return "angular_odometry_reliability must not be negative";
  if (!(min_surface_spread >= 0.0 && min_surface_spread <= 0.5)) return "min_surface_spread must be in [0, 0.5]";
  return "";
}

}  // namespace contextslam::mapping
