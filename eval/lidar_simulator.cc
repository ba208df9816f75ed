#include "eval/lidar_simulator.h"

#include <algorithm>
#include <cmath>

namespace contextslam::eval {

double CastRayOnWalls(const WallBitmap& walls, const Eigen::Vector2d& origin_m, double angle_rad, double max_range_m) {
  // Work in cell units: the ray is g + t·d with g the origin in cells, t in cells.
  const double res = walls.resolution_m;
  const double gx = (origin_m.x() - walls.origin_m.x()) / res;
  const double gy = (origin_m.y() - walls.origin_m.y()) / res;
  const double dx = std::cos(angle_rad), dy = std::sin(angle_rad);
  int ix = static_cast<int>(std::floor(gx));
  int iy = static_cast<int>(std::floor(gy));
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : inf;
  const double t_delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : inf;
  double t_max_x = dx != 0.0 ? ((ix + (dx > 0.0 ? 1 : 0)) - gx) / dx : inf;
  double t_max_y = dy != 0.0 ? ((iy + (dy > 0.0 ? 1 : 0)) - gy) / dy : inf;
  const double t_limit = max_range_m / res;
  double t = 0.0;
  while (t <= t_limit) {
    if (walls.IsWallCell(ix, iy)) return t * res;
    // Leaving the bitmap for good: nothing more to hit.
    if ((ix < 0 && step_x < 0) || (ix >= walls.width && step_x > 0) || (iy < 0 && step_y < 0) ||
        (iy >= walls.height && step_y > 0)) {
      return kNoHit;
    }
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_delta_x;
      ix += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_delta_y;
      iy += step_y;
    }
  }
  return kNoHit;
}

double CastRayOnCircle(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& direction, const Circle& circle) {
  // |o + t·d - c|² = r²  with |d| = 1:  t² + 2·b·t + c0 = 0.
  const Eigen::Vector2d oc = origin_m - circle.center_m;
  const double b = direction.dot(oc);
  const double c0 = oc.squaredNorm() - circle.radius_m * circle.radius_m;
  if (c0 <= 0.0) return kNoHit;  // inside: the leg cannot be seen from within
  const double discriminant = b * b - c0;
  if (discriminant < 0.0) return kNoHit;
  const double t = -b - std::sqrt(discriminant);
  return t > 0.0 ? t : kNoHit;
}

LidarSimulator::LidarSimulator(const LidarSettings& settings) : settings_(settings) {
  const bool full_circle = settings.fov_rad >= 2.0 * M_PI - 1e-9;
  if (settings.beams > 1) {
    angle_increment_rad_ = settings.fov_rad / (full_circle ? settings.beams : settings.beams - 1);
    angle_min_rad_ = -0.5 * settings.fov_rad;
  }
}

void LidarSimulator::TrueRanges(const WallBitmap& walls, const std::vector<Circle>& legs,
                                const frontend::Pose2& laser_pose, std::vector<double>* ranges_m,
                                std::vector<int>* hit_legs) const {
  const int n = settings_.beams;
  const double max_range = settings_.max_range_m;
  ranges_m->assign(static_cast<std::size_t>(n), kNoHit);
  if (hit_legs) hit_legs->assign(static_cast<std::size_t>(n), kNoLeg);
  const Eigen::Vector2d origin = laser_pose.Translation();
  for (int i = 0; i < n; ++i) {
    const double angle = laser_pose.theta_rad + angle_min_rad_ + i * angle_increment_rad_;
    (*ranges_m)[i] = CastRayOnWalls(walls, origin, angle, max_range);
  }
  // Legs: only the beams whose angle falls within a leg's angular extent can hit it.
  const double two_pi = 2.0 * M_PI;
  for (std::size_t leg_index = 0; leg_index < legs.size(); ++leg_index) {
    const Circle& leg = legs[leg_index];
    const Eigen::Vector2d rel = leg.center_m - origin;
    const double d = rel.norm();
    if (d <= leg.radius_m || d - leg.radius_m > max_range) continue;
    const double half_width = std::asin(leg.radius_m / d);
    const double bearing = std::atan2(rel.y(), rel.x()) - laser_pose.theta_rad;
    // Offset of the extent's lower edge from the first beam, in [0, 2 pi).
    double u = std::fmod(bearing - half_width - angle_min_rad_, two_pi);
    if (u < 0.0) u += two_pi;
    for (const double start : {u, u - two_pi}) {
      if (angle_increment_rad_ <= 0.0) {
        if (start <= 0.0 && start + 2.0 * half_width >= 0.0) {
          const double angle = laser_pose.theta_rad + angle_min_rad_;
          const double r = CastRayOnCircle(origin, {std::cos(angle), std::sin(angle)}, leg);
          if (r <= max_range && r < (*ranges_m)[0]) {
            (*ranges_m)[0] = r;
            if (hit_legs) (*hit_legs)[0] = static_cast<int>(leg_index);
          }
        }
        continue;
      }
      const int first = std::max(0, static_cast<int>(std::ceil(start / angle_increment_rad_)));
      const int last = std::min(n - 1, static_cast<int>(std::floor((start + 2.0 * half_width) / angle_increment_rad_)));
      for (int i = first; i <= last; ++i) {
        const double angle = laser_pose.theta_rad + angle_min_rad_ + i * angle_increment_rad_;
        const double r = CastRayOnCircle(origin, {std::cos(angle), std::sin(angle)}, leg);
        if (r <= max_range && r < (*ranges_m)[i]) {
          (*ranges_m)[i] = r;
          if (hit_legs) (*hit_legs)[i] = static_cast<int>(leg_index);
        }
      }
    }
  }
}

frontend::LaserScan LidarSimulator::Scan(const WallBitmap& walls, const std::vector<Circle>& legs,
                                         const frontend::Pose2& laser_pose, double timestamp_s, std::mt19937_64& rng,
                                         std::vector<int>* hit_legs) const {
  std::vector<double> ranges;
  TrueRanges(walls, legs, laser_pose, &ranges, hit_legs);
  frontend::LaserScan scan;
  scan.timestamp_s = timestamp_s;
  scan.angle_min_rad = angle_min_rad_;
  scan.angle_increment_rad = angle_increment_rad_;
  scan.range_min_m = 0.0;
  scan.range_max_m = settings_.max_range_m;
  scan.ranges_m.resize(ranges.size());
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (ranges[i] == kNoHit) {
      scan.ranges_m[i] = static_cast<float>(NoReturnRange());
    } else {
      const double noisy = std::max(0.0, ranges[i] + settings_.sigma_m * noise(rng));
      scan.ranges_m[i] = static_cast<float>(std::round(noisy / kRangeResolutionM) * kRangeResolutionM);
    }
  }
  return scan;
}

}  // namespace contextslam::eval
