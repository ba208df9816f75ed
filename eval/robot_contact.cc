#include "eval/robot_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace contextslam::eval {

bool DiscTouchesWalls(const WallBitmap& walls, const Eigen::Vector2d& center_m, double radius_m) {
  const Eigen::Vector2i low = walls.CellOf(center_m - Eigen::Vector2d::Constant(radius_m));
  const Eigen::Vector2i high = walls.CellOf(center_m + Eigen::Vector2d::Constant(radius_m));
  const double half = 0.5 * walls.resolution_m;
  for (int iy = low.y(); iy <= high.y(); ++iy) {
    for (int ix = low.x(); ix <= high.x(); ++ix) {
      if (!walls.IsWallCell(ix, iy)) continue;
      // Distance from the centre to the nearest point of the square cell.
      const Eigen::Vector2d offset = (center_m - walls.CellCenter(ix, iy)).cwiseAbs();
      const Eigen::Vector2d outside = (offset.array() - half).max(0.0).matrix();
      if (outside.squaredNorm() < radius_m * radius_m) return true;
    }
  }
  return false;
}

double DiscClearance(const std::vector<Circle>& circles, const Eigen::Vector2d& center_m, double radius_m) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const Circle& circle : circles) {
    clearance = std::min(clearance, (circle.center_m - center_m).norm() - circle.radius_m - radius_m);
  }
  return clearance;
}

}  // namespace contextslam::eval
