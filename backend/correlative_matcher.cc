#include "backend/correlative_matcher.h"

#include <cmath>

#include <Eigen/Geometry>

namespace contextslam::backend {

CorrelativeMatch SearchCorrelative(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                   const frontend::Pose2& initial, const CorrelativeSearchOptions& options) {
  CorrelativeMatch best;
  if (points.empty() || field.empty()) return best;
  const int linear_steps = static_cast<int>(std::floor(options.window_m / options.linear_step_m + 1e-9));
  const int angular_steps = static_cast<int>(std::floor(options.window_rad / options.angular_step_rad + 1e-9));
  const std::size_t min_known =
      static_cast<std::size_t>(std::ceil(options.min_known_fraction * static_cast<double>(points.size())));
  std::vector<Eigen::Vector2d> rotated(points.size());
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double theta = initial.theta_rad + a * options.angular_step_rad;
    const Eigen::Rotation2Dd rotation(theta);
    for (std::size_t i = 0; i < points.size(); ++i) rotated[i] = rotation * points[i];
    for (int iy = -linear_steps; iy <= linear_steps; ++iy) {
      for (int ix = -linear_steps; ix <= linear_steps; ++ix) {
        const Eigen::Vector2d t(initial.x_m + ix * options.linear_step_m, initial.y_m + iy * options.linear_step_m);
        double sum = 0.0;
        std::size_t known = 0;
        for (const Eigen::Vector2d& p : rotated) {
          const float value = field.At(p + t);
          if (value < 0.0f) continue;
          sum += value;
          ++known;
        }
        if (known < min_known || known == 0) continue;
        const double score = sum / static_cast<double>(known);
        if (!best.ok || score > best.score) best = {frontend::Pose2(t.x(), t.y(), theta), score, true};
      }
    }
  }
  return best;
}

}  // namespace contextslam::backend
