#include "eval/wall_bitmap.h"

#include <cmath>

namespace contextslam::eval {

Eigen::Vector2i WallBitmap::CellOf(const Eigen::Vector2d& p_m) const {
  return {static_cast<int>(std::floor((p_m.x() - origin_m.x()) / resolution_m)),
          static_cast<int>(std::floor((p_m.y() - origin_m.y()) / resolution_m))};
}

Eigen::Vector2d WallBitmap::CellCenter(int ix, int iy) const {
  return {origin_m.x() + (ix + 0.5) * resolution_m, origin_m.y() + (iy + 0.5) * resolution_m};
}

bool WallBitmap::IsWall(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2i c = CellOf(p_m);
  return IsWallCell(c.x(), c.y());
}

bool WallBitmap::IsInside(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2i c = CellOf(p_m);
  return Contains(c.x(), c.y());
}

}  // namespace contextslam::eval
