#pragma once

#include <cstdlib>
#include <string>

#include "frontend/laser_scan.h"
#include "frontend/pose2.h"
#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

struct ScanInsertionOptions {
  // A hit farther than this is not trusted as an obstacle (the beam's footprint is too wide);
  // its beam still clears the cells up to this range.
  double max_usable_range_m = 30.0;
  // A no-return beam (range at or beyond the scan's maximum) saw nothing up to its maximum:
  // it clears free space this far along the beam and never marks an obstacle.
  double no_return_clear_range_m = 5.0;
  // Beams whose static weight is below this (they hit a moving person) are not integrated.
  double min_static_weight = 0.5;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// Integrates 'scan' taken at 'robot_pose' (world frame; the scan's laser_offset places the laser
// on the robot) into 'grid' by ray casting: every cell a beam passes gets the miss log-odds, the
// cell where it ends the hit log-odds. Cells are traced with Bresenham's line algorithm.
void InsertScan(const frontend::Pose2& robot_pose, const frontend::LaserScan& scan, const ScanInsertionOptions& options,
                OccupancyGrid* grid);

// Calls 'visit(cell)' for every cell on the Bresenham line from 'from' to 'to', both included.
template <typename Visitor>
void TraceLine(const CellIndex& from, const CellIndex& to, Visitor&& visit) {
  const int dx = std::abs(to.x - from.x), sx = from.x < to.x ? 1 : -1;
  const int dy = -std::abs(to.y - from.y), sy = from.y < to.y ? 1 : -1;
  int error = dx + dy;
  CellIndex cell = from;
  for (;;) {
    visit(cell);
    if (cell == to) return;
    // Without branches: which way a line steps is irregular, and a branch on it is mispredicted
    // about every other cell.
    const int doubled = 2 * error;
    const int step_x = doubled >= dy, step_y = doubled <= dx;
    error += step_x * dy + step_y * dx;
    cell.x += step_x * sx;
    cell.y += step_y * sy;
  }
}

}  // namespace contextslam::mapping
