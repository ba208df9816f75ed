#pragma once

#include <vector>

#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_inserter.h"

namespace contextslam::mapping {

// The `odometry` method: every scan integrated at the robot's odometry pose, with no
// correction. It shows the raw data and is the lower bound every SLAM method must beat.
MappingResult MapByDeadReckoning(const std::vector<frontend::SensorFrame>& frames,
                                 const OccupancyGridOptions& grid_options,
                                 const ScanInsertionOptions& insertion_options,
                                 const ProgressCallback& progress = {});

}  // namespace contextslam::mapping
