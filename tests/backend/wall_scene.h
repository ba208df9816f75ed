#pragma once

#include <vector>

#include <Eigen/Core>

#include "frontend/pose2.h"
#include "mapping/occupancy_grid.h"

namespace contextslam::backend::test {

// An L-shaped set of walls (a 4 × 3 m corner plus a 0.5 m box) drawn straight into a grid as
// occupied cells, the cells between them free: the scan's end points are points on those walls.
struct Scene {
  mapping::OccupancyGrid grid;
  std::vector<Eigen::Vector2d> wall_points;  // world frame, every 0.02 m
};

inline Scene MakeScene() {
  Scene s;
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = static_cast<int>((b - a).norm() / 0.02);
    for (int i = 0; i <= n; ++i) s.wall_points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  wall({0.0, 0.0}, {4.0, 0.0});
  wall({0.0, 0.0}, {0.0, 3.0});
  wall({2.0, 1.5}, {2.5, 1.5});
  wall({2.5, 1.5}, {2.5, 2.0});
  for (double x = 0.05; x < 4.0; x += 0.05) {
    for (double y = 0.05; y < 3.0; y += 0.05) s.grid.AddLogOdds(s.grid.WorldToCell({x, y}), -1.0f);
  }
  for (const auto& p : s.wall_points) s.grid.AddLogOdds(s.grid.WorldToCell(p), 3.0f);
  return s;
}

// The wall points seen from 'pose', in its frame.
inline std::vector<Eigen::Vector2d> PointsFrom(const Scene& s, const frontend::Pose2& pose) {
  std::vector<Eigen::Vector2d> points;
  const frontend::Pose2 inverse = pose.Inverse();
  for (std::size_t i = 0; i < s.wall_points.size(); i += 3) points.push_back(inverse.TransformPoint(s.wall_points[i]));
  return points;
}

}  // namespace contextslam::backend::test
