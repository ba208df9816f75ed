#pragma once

#include "frontend/laser_scan.h"

namespace contextslam::search {

// How far a corridor 2 × 'half_width_m' wide, leaving the robot's centre in direction
// 'direction_rad' (robot frame, 0 straight ahead), runs before a beam of 'scan' ends in it;
// +infinity when none does. Beams are placed through the scan's mounting on the robot.
double FreeCorridorLength(const frontend::LaserScan& scan, double direction_rad, double half_width_m);

}  // namespace contextslam::search
