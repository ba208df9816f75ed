#include "backend/correlative_matcher.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace contextslam::backend {

CorrelativeMatch SearchCorrelative(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                   const frontend::Pose2& initial, const CorrelativeSearchOptions& options) {
  CorrelativeMatch best;
  if (points.empty() || field.empty()) return best;
  // The translation lattice in whole cells of the field: a shift by k cells moves every point's
  // cell by k, so each rotation's cells are computed once and each translation only adds.
  const int step_cells = std::max(1, static_cast<int>(std::lround(options.linear_step_m / field.resolution())));
  const double step_m = step_cells * field.resolution();
  const int linear_steps = static_cast<int>(std::floor(options.window_m / step_m + 1e-9));
  const int angular_steps = static_cast<int>(std::floor(options.window_rad / options.angular_step_rad + 1e-9));
  const std::size_t min_known = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(options.min_known_fraction * static_cast<double>(points.size()))));
  const Eigen::Vector2d t0(initial.x_m, initial.y_m);
  std::vector<Eigen::Vector2i> cells(points.size());
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double theta = initial.theta_rad + a * options.angular_step_rad;
    const Eigen::Rotation2Dd rotation(theta);
    for (std::size_t i = 0; i < points.size(); ++i) cells[i] = field.CellOf(rotation * points[i] + t0);
    for (int iy = -linear_steps; iy <= linear_steps; ++iy) {
      for (int ix = -linear_steps; ix <= linear_steps; ++ix) {
        const int dx = ix * step_cells, dy = iy * step_cells;
        double sum = 0.0;
        std::size_t known = 0;
        for (const Eigen::Vector2i& c : cells) {
          const float value = field.ValueOfCell(c.x() + dx, c.y() + dy);
          if (value < 0.0f) continue;
          sum += value;
          ++known;
        }
        if (known < min_known) continue;
        const double score = sum / static_cast<double>(known);
        if (!best.ok || score > best.score) {
          best = {frontend::Pose2(t0.x() + ix * step_m, t0.y() + iy * step_m, theta), score, true};
        }
      }
    }
  }
  return best;
}

}  // namespace contextslam::backend
