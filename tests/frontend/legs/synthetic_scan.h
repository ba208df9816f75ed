#pragma once

// Scans of walls (segments) and legs (circles) cast exactly, for the leg detector's tests.

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"

namespace contextslam::frontend::legs::testing {

struct Wall {
  Eigen::Vector2d a, b;
};
struct Leg {
  Eigen::Vector2d center;
  double radius = 0.06;
};

// A 271-beam, 270° scan from the origin (laser frame), range_max 10 m, no noise.
inline LaserScan CastScan(const std::vector<Wall>& walls, const std::vector<Leg>& legs, int beams = 271,
                          double fov_rad = 1.5 * M_PI) {
  LaserScan scan;
  scan.angle_min_rad = -0.5 * fov_rad;
  scan.angle_increment_rad = fov_rad / (beams - 1);
  scan.range_max_m = 10.0;
  for (int i = 0; i < beams; ++i) {
    const double angle = scan.angle_min_rad + i * scan.angle_increment_rad;
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double best = std::numeric_limits<double>::infinity();
    for (const Wall& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
      const double s = (w.a.x() * d.y() - w.a.y() * d.x()) / den;
      if (t > 1e-9 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    for (const Leg& l : legs) {
      const double b = -d.dot(l.center);
      const double c0 = l.center.squaredNorm() - l.radius * l.radius;
      const double disc = b * b - c0;
      if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) best = std::min(best, -b - std::sqrt(disc));
    }
    scan.ranges_m.push_back(best <= scan.range_max_m ? static_cast<float>(best) : 11.0f);
  }
  return scan;
}

}  // namespace contextslam::frontend::legs::testing
