#pragma once

#include <functional>
#include <vector>

#include "frontend/trajectory_io.h"
#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

// What every mapping method produces: the map and one robot pose (world frame) per laser scan.
struct MappingResult {
  OccupancyGrid grid;
  std::vector<frontend::StampedPose> trajectory;
};

// Called after each processed frame with (frames done, frames in all).
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

}  // namespace contextslam::mapping
