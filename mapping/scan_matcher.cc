#include "mapping/scan_matcher.h"

#include <cmath>
#include <limits>

namespace contextslam::mapping {

PreparedScan PrepareScan(const frontend::LaserScan& scan, const ScanMatcherOptions& options) {
  PreparedScan prepared;
  const double spacing = std::abs(scan.angle_increment_rad);
  const auto stride = static_cast<std::size_t>(
      spacing > 0.0 ? std::max(1.0, std::ceil(options.min_beam_spacing_rad / spacing - 1e-9)) : 1.0);
  for (std::size_t i = 0; i < scan.size(); i += stride) {
    if (!scan.IsValid(i) || scan.IsNoReturn(i) || scan.ranges_m[i] > options.max_range_m) continue;
    if (scan.StaticWeight(i) < 0.5f) continue;
    const double angle = scan.laser_offset.theta_rad + scan.BeamAngle(i);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    prepared.directions.push_back(direction);
    prepared.end_points.push_back(scan.laser_offset.Translation() + scan.ranges_m[i] * direction);
  }
  prepared.beams = prepared.end_points.size();
  return prepared;
}

template <typename Visitor>
void ScanMatcher::ForEachBeam(const OccupancyGrid& grid, const frontend::Pose2& pose,
                              const PreparedScan& scan, Visitor&& visit) const {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  // The cell just before the end point, along the beam, must not be occupied: it keeps the
  // matcher from snapping to the far side of a thin wall (GMapping's free-cell test).
  const double free_step = std::sqrt(2.0) * grid.resolution();
  const int k = options_.kernel_size;
  const auto occupied = static_cast<float>(options_.occupied_log_odds);
  constexpr int kTile = OccupancyGrid::kTileSize;
  for (std::size_t b = 0; b < scan.beams; ++b) {
    const Eigen::Vector2d& p = scan.end_points[b];
    const Eigen::Vector2d& d = scan.directions[b];
    const Eigen::Vector2d hit(pose.x_m + c * p.x() - s * p.y(), pose.y_m + s * p.x() + c * p.y());
    const Eigen::Vector2d free = hit - free_step * Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const CellIndex hit_cell = grid.WorldToCell(hit);
    const CellIndex free_cell = grid.WorldToCell(free);
    const int fx = free_cell.x - hit_cell.x, fy = free_cell.y - hit_cell.y;
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](const CellIndex& cell, const GridCell& content, float free_log_odds) {
      if (content.hits == 0 || content.log_odds <= occupied || free_log_odds > occupied) return;
      const double d2 = (hit - grid.MeanHitPoint(cell, content)).squaredNorm();
      if (d2 < best) best = d2;
    };
    // Fast path: kernel and free cells all inside one tile, read straight from its array.
    const int ox = OccupancyGrid::OffsetInTile(hit_cell.x), oy = OccupancyGrid::OffsetInTile(hit_cell.y);
    const int reach = k + 2;  // |fx|, |fy| <= 2 (the free point is 1.5 cells back)
    const GridCell* tile = nullptr;
    if (ox >= reach && oy >= reach && ox < kTile - reach && oy < kTile - reach) {
      tile = grid.TileCells(OccupancyGrid::TileOf(hit_cell.x), OccupancyGrid::TileOf(hit_cell.y));
      if (tile == nullptr) {
        visit(-1.0);  // nothing was ever mapped here
        continue;
      }
    }
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        const CellIndex cell{hit_cell.x + dx, hit_cell.y + dy};
        if (tile != nullptr) {
          const GridCell& content = tile[(oy + dy) * kTile + ox + dx];
          if (content.hits == 0) continue;
          consider(cell, content, tile[(oy + dy + fy) * kTile + ox + dx + fx].log_odds);
        } else {
          const GridCell& content = grid.Cell(cell);
          if (content.hits == 0) continue;
          consider(cell, content, grid.LogOdds({cell.x + fx, cell.y + fy}));
        }
      }
    }
    visit(std::isfinite(best) ? best : -1.0);
  }
}

double ScanMatcher::Score(const OccupancyGrid& grid, const frontend::Pose2& pose,
                          const PreparedScan& scan) const {
  double score = 0.0;
  const double inverse_sigma = 1.0 / options_.score_sigma;
  ForEachBeam(grid, pose, scan, [&](double d2) {
    if (d2 >= 0.0) score += std::exp(-d2 * inverse_sigma);
  });
  return score;
}

double ScanMatcher::LogLikelihood(const OccupancyGrid& grid, const frontend::Pose2& pose,
                                  const PreparedScan& scan) const {
  double log_likelihood = 0.0;
  const double no_hit = options_.null_likelihood / options_.likelihood_sigma;
  const double inverse_sigma = 1.0 / options_.likelihood_sigma;
  ForEachBeam(grid, pose, scan, [&](double d2) { log_likelihood += d2 >= 0.0 ? -d2 * inverse_sigma : no_hit; });
  return log_likelihood;
}

ScanMatch ScanMatcher::Match(const OccupancyGrid& grid, const frontend::Pose2& initial,
                             const PreparedScan& scan) const {
  frontend::Pose2 current = initial;
  double current_score = Score(grid, current, scan);
  double linear = options_.linear_step_m;
  double angular = options_.angular_step_rad;
  int refinement = 0;
  double best_score = -1.0;
  // GMapping's optimize(): try the six axis moves, keep the best; when none improves, halve the
  // steps, until 'refinements' halvings found nothing.
  do {
    if (best_score >= current_score) {
      ++refinement;
      linear *= 0.5;
      angular *= 0.5;
    }
    best_score = current_score;
    frontend::Pose2 best_pose = current;
    const frontend::Pose2 moves[6] = {
        {current.x_m + linear, current.y_m, current.theta_rad},
        {current.x_m - linear, current.y_m, current.theta_rad},
        {current.x_m, current.y_m + linear, current.theta_rad},
        {current.x_m, current.y_m - linear, current.theta_rad},
        {current.x_m, current.y_m, current.theta_rad + angular},
        {current.x_m, current.y_m, current.theta_rad - angular},
    };
    for (const frontend::Pose2& candidate : moves) {
      const double score = Score(grid, candidate, scan);
      if (score > current_score) {
        current_score = score;
        best_pose = candidate;
      }
    }
    current = best_pose;
  } while (current_score > best_score || refinement < options_.refinements);
  return {current, current_score, current_score > options_.min_score};
}

}  // namespace contextslam::mapping
