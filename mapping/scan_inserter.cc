#include "mapping/scan_inserter.h"

#include <algorithm>
#include <cmath>

namespace contextslam::mapping {

void InsertScan(const frontend::Pose2& robot_pose, const frontend::LaserScan& scan, const ScanInsertionOptions& options,
                OccupancyGrid* grid) {
  const frontend::Pose2 laser_pose = robot_pose.Compose(scan.laser_offset);
  const CellIndex origin = grid->WorldToCell(laser_pose.Translation());
  const auto miss = static_cast<float>(grid->options().log_odds_miss);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i) || scan.StaticWeight(i) < options.min_static_weight) continue;
    const bool no_return = scan.IsNoReturn(i);
    const double range = scan.ranges_m[i];
    const bool obstacle = !no_return && range <= options.max_usable_range_m;
    const double free_length =
        no_return ? options.no_return_clear_range_m : std::min(range, options.max_usable_range_m);
    const double angle = laser_pose.theta_rad + scan.BeamAngle(i);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d end_point = laser_pose.Translation() + free_length * direction;
    const CellIndex end = grid->WorldToCell(end_point);
    OccupancyGrid::WriteCursor cursor;
    TraceLine(origin, end, [&](const CellIndex& cell) {
      if (cell != end) grid->AddLogOdds(cell, miss, &cursor);
    });
    if (obstacle) {
      grid->AddHit(end_point);
    } else {
      grid->AddLogOdds(end, miss);
    }
  }
}

std::string ScanInsertionOptions::Validate() const {
  if (!(max_usable_range_m > 0.0)) return "max_usable_range_m must be positive";
  if (!(no_return_clear_range_m >= 0.0)) return "no_return_clear_range_m must not be negative";
  return "";
}

}  // namespace contextslam::mapping
