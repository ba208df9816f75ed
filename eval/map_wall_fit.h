#pragma once

#include <cstddef>
#include <string>

#include "eval/world.h"
#include "frontend/input_error.h"
#include "frontend/pgm_reader.h"
#include "frontend/pose2.h"

namespace contextslam::eval {

// How well a map's obstacles lie on a simulated world's true walls.
struct MapWallFit {
  std::size_t occupied = 0;   // occupied cells of the map
  std::size_t off_walls = 0;  // of them, farther than the tolerance from every wall cell
  frontend::Pose2 alignment;  // the rigid motion of the map into the world that was scored
  double OffWallShare() const { return occupied == 0 ? 0.0 : static_cast<double>(off_walls) / occupied; }
};

// Compares the occupied pixels (value 0) of a map image (resolution 'resolution_m', bottom-left
// corner at 'origin' in the map frame, as map.yaml gives them) with the walls of 'world'. The
// map frame is the odometry's, whose start the simulator puts at the true start pose, so a map
// of a simulated log is in the world frame, up to the map's own error. So that a map's offset
// as a whole does not count (that is the trajectory error's business), the map is first moved
// by the rigid motion within ±0.5 m and ±2° that leaves the fewest cells off the walls. A cell
// counts as off the walls when its centre lies farther than 'tolerance_m' from every wall cell.
MapWallFit FitMapToWalls(const frontend::GreyImage& map, double resolution_m, const Eigen::Vector2d& origin,
                         const World& world, double tolerance_m);

// The same from a map.yaml (map_server format) and the image it names.
frontend::Result<MapWallFit> FitMapFileToWalls(const std::string& map_yaml, const World& world, double tolerance_m);

}  // namespace contextslam::eval
