#pragma once

#include <vector>

#include "frontend/sensor_frame.h"
#include "mapping/mapping_result.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scan_inserter.h"

namespace contextslam::mapping {

// The `odometry` method: every scan integrated at the robot's odometry pose, with no
// correction. It shows the raw data and is the lower bound every SLAM method must beat.
// The same, one frame at a time.
class DeadReckoningMapper {
 public:
  DeadReckoningMapper(const OccupancyGridOptions& grid_options, const ScanInsertionOptions& insertion_options)
      : insertion_(insertion_options), result_{OccupancyGrid(grid_options), {}} {}
  void AddFrame(const frontend::SensorFrame& frame);
  const MappingResult& result() const { return result_; }

 private:
  ScanInsertionOptions insertion_;
  MappingResult result_;
};

MappingResult MapByDeadReckoning(const std::vector<frontend::SensorFrame>& frames,
                                 const OccupancyGridOptions& grid_options,
                                 const ScanInsertionOptions& insertion_options, const ProgressCallback& progress = {});

}  // namespace contextslam::mapping
