#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace contextslam::eval {

// The walls of a simulated world: a grid of square cells, 'resolution_m' on a side, whose
// bottom-left corner is at 'origin_m' in the world frame (metres, x right, y up). Cell (ix, iy)
// covers [origin.x + ix·res, origin.x + (ix+1)·res] × [origin.y + iy·res, origin.y + (iy+1)·res];
// iy counts from the bottom, so row iy is image row (height - 1 - iy) of the PGM.
struct WallBitmap {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> occupied;  // width * height, index iy * width + ix, 1 = wall

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  // Whether cell (ix, iy) is a wall; cells outside the bitmap are not.
  bool IsWallCell(int ix, int iy) const {
    return Contains(ix, iy) && occupied[static_cast<std::size_t>(iy) * width + ix] != 0;
  }
  // The cell holding world point 'p_m' (may be outside the bitmap).
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p_m) const;
  // The world position of the centre of cell (ix, iy).
  Eigen::Vector2d CellCenter(int ix, int iy) const;
  // Whether world point 'p_m' lies in a wall cell.
  bool IsWall(const Eigen::Vector2d& p_m) const;
  // Whether 'p_m' lies inside the bitmap's extent.
  bool IsInside(const Eigen::Vector2d& p_m) const;
  // World size in metres.
  double WidthM() const { return width * resolution_m; }
  double HeightM() const { return height * resolution_m; }
};

}  // namespace contextslam::eval
