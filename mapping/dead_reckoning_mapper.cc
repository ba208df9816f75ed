#include "mapping/dead_reckoning_mapper.h"

namespace contextslam::mapping {

MappingResult MapByDeadReckoning(const std::vector<frontend::SensorFrame>& frames,
                                 const OccupancyGridOptions& grid_options,
                                 const ScanInsertionOptions& insertion_options,
                                 const ProgressCallback& progress) {
  MappingResult result{OccupancyGrid(grid_options), {}};
  result.trajectory.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const frontend::SensorFrame& frame = frames[i];
    InsertScan(frame.odometry.pose, frame.scan, insertion_options, &result.grid);
    result.trajectory.push_back({frame.timestamp_s, frame.odometry.pose});
    if (progress) progress(i + 1, frames.size());
  }
  return result;
}

}  // namespace contextslam::mapping
