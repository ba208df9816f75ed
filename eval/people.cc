#include "eval/people.h"

#include <algorithm>
#include <cmath>

namespace contextslam::eval {

People::People(std::vector<PersonPath> paths, const LegOptions& options)
    : paths_(std::move(paths)), walker_cumulative_m_(paths_.size()), options_(options) {
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    if (paths_[i].type != PersonPath::Type::kWalker) continue;
    auto& cumulative = walker_cumulative_m_[i];
    cumulative.push_back(0.0);
    for (std::size_t k = 1; k < paths_[i].waypoints_m.size(); ++k) {
      cumulative.push_back(cumulative.back() + (paths_[i].waypoints_m[k] - paths_[i].waypoints_m[k - 1]).norm());
    }
  }
}

Eigen::Vector2d People::WalkerPosition(std::size_t i, double distance_m, double* heading_rad) const {
  const auto& points = paths_[i].waypoints_m;
  const auto& cumulative = walker_cumulative_m_[i];
  const double length = cumulative.back();
  if (length <= 0.0) {
    if (heading_rad) *heading_rad = 0.0;
    return points.front();
  }
  // Out along the polyline and back again: position on a loop of twice the length.
  double s = std::fmod(distance_m, 2.0 * length);
  const bool returning = s > length;
  if (returning) s = 2.0 * length - s;
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative.begin(), 1), points.size() - 1);
  const Eigen::Vector2d a = points[k - 1], b = points[k];
  const double segment = cumulative[k] - cumulative[k - 1];
  const double f = segment > 0.0 ? (s - cumulative[k - 1]) / segment : 0.0;
  if (heading_rad) {
    const Eigen::Vector2d d = returning ? Eigen::Vector2d(a - b) : Eigen::Vector2d(b - a);
    *heading_rad = std::atan2(d.y(), d.x());
  }
  return a + f * (b - a);
}

double People::WalkerPeriod(std::size_t i) const {
  const PersonPath& p = paths_[i];
  if (p.type != PersonPath::Type::kWalker || p.speed_mps <= 0.0) return 0.0;
  return 2.0 * walker_cumulative_m_[i].back() / p.speed_mps;
}

Eigen::Vector2d People::BodyPosition(std::size_t i, double t_s, double* heading_rad) const {
  const PersonPath& p = paths_[i];
  if (p.type == PersonPath::Type::kWalker) return WalkerPosition(i, p.speed_mps * t_s, heading_rad);
  const double angle = p.phase_rad + p.speed_mps / p.radius_m * t_s;  // counter-clockwise
  if (heading_rad) *heading_rad = angle + 0.5 * M_PI;
  return p.center_m + p.radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

std::array<Circle, 2> People::PersonLegs(std::size_t i, double t_s) const {
  double heading = 0.0;
  const Eigen::Vector2d body = BodyPosition(i, t_s, &heading);
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const double gait = 2.0 * M_PI * paths_[i].speed_mps * t_s / options_.stride_length_m;
  const double swing = options_.swing_amplitude_m * std::sin(gait);
  const double half = 0.5 * options_.leg_separation_m;
  return {Circle{body + half * left + swing * forward, options_.leg_radius_m},
          Circle{body - half * left - swing * forward, options_.leg_radius_m}};
}

void People::Legs(double t_s, std::vector<Circle>* legs) const {
  legs->clear();
  legs->reserve(2 * paths_.size());
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    const std::array<Circle, 2> pair = PersonLegs(i, t_s);
    legs->push_back(pair[0]);
    legs->push_back(pair[1]);
  }
}

std::vector<Circle> People::Legs(double t_s) const {
  std::vector<Circle> legs;
  Legs(t_s, &legs);
  return legs;
}

}  // namespace contextslam::eval
