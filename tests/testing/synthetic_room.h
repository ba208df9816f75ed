#pragma once

// A small synthetic scene for scan-matching tests: an irregular room, exact ray casting, and a
// map made of scans taken at known poses.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"
#include "frontend/pose2.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_inserter.h"

namespace contextslam::testing {

using frontend::LaserScan;
using frontend::Pose2;
using mapping::InsertScan;
using mapping::OccupancyGrid;

struct Segment {
  Eigen::Vector2d a, b;
};

// An irregular six-sided room of 6 × 4 m (one corner cut at the top right, one at the top
// left) with three boxes, one of them against the bottom wall. No symmetry, so the scan fixes
// the pose.
inline std::vector<Segment> Room() {
  const std::vector<Eigen::Vector2d> outline = {{0.0, 0.0}, {6.0, 0.0}, {6.0, 2.5}, {5.2, 4.0}, {1.5, 4.0}, {0.0, 3.2}};
  std::vector<Segment> walls;
  for (std::size_t i = 0; i < outline.size(); ++i) walls.push_back({outline[i], outline[(i + 1) % outline.size()]});
  auto box = [&](double x0, double y0, double x1, double y1) {
    walls.push_back({{x0, y0}, {x1, y0}});
    walls.push_back({{x1, y0}, {x1, y1}});
    walls.push_back({{x1, y1}, {x0, y1}});
    walls.push_back({{x0, y1}, {x0, y0}});
  };
  box(1.0, 0.8, 1.5, 1.3);
  box(4.0, 2.6, 4.6, 3.0);
  box(3.0, 0.0, 3.3, 0.6);
  return walls;
}

// Distance along the ray from 'origin' in direction 'd' (unit) to the first wall, or infinity.
inline double CastRay(const std::vector<Segment>& walls, const Eigen::Vector2d& origin, const Eigen::Vector2d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& w : walls) {
    const Eigen::Vector2d e = w.b - w.a;
    const double denominator = d.x() * e.y() - d.y() * e.x();
    if (std::abs(denominator) < 1e-12) continue;  // parallel
    const Eigen::Vector2d ao = w.a - origin;
    const double t = (ao.x() * e.y() - ao.y() * e.x()) / denominator;  // along the ray
    const double s = (ao.x() * d.y() - ao.y() * d.x()) / denominator;  // along the wall
    if (t > 1e-9 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
  }
  return best;
}

// A 360-beam, 1° scan taken at 'pose' among 'walls', with Gaussian range noise of 'sigma_m'
// (the simulator's lidar has 0.01 m); beams that hit nothing are no-returns at 12 m.
inline LaserScan SyntheticScanAmong(const std::vector<Segment>& walls, const Pose2& pose, double sigma_m,
                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  LaserScan scan;
  scan.angle_min_rad = -M_PI;
  scan.angle_increment_rad = 2.0 * M_PI / 360.0;
  scan.range_min_m = 0.05;
  scan.range_max_m = 12.0;
  for (int i = 0; i < 360; ++i) {
    const double angle = pose.theta_rad + scan.BeamAngle(static_cast<std::size_t>(i));
    const double r = CastRay(walls, pose.Translation(), {std::cos(angle), std::sin(angle)});
    scan.ranges_m.push_back(static_cast<float>(std::isfinite(r) ? r + noise(rng) : scan.range_max_m));
  }
  return scan;
}

// The same in Room().
inline LaserScan SyntheticScan(const Pose2& pose, double sigma_m, std::uint64_t seed) {
  return SyntheticScanAmong(Room(), pose, sigma_m, seed);
}

// The map: scans from five poses spread over the room, inserted at their true poses.
inline OccupancyGrid RoomMap() {
  OccupancyGrid grid;  // 0.05 m cells
  const std::vector<Pose2> poses = {
      {0.8, 2.0, 0.0}, {2.5, 2.0, 0.3}, {4.5, 1.5, -0.5}, {3.0, 3.2, 1.0}, {5.0, 1.0, 2.0}};
  for (std::size_t i = 0; i < poses.size(); ++i)
    InsertScan(poses[i], SyntheticScan(poses[i], 0.01, 100 + i), {}, &grid);
  return grid;
}

}  // namespace contextslam::testing
