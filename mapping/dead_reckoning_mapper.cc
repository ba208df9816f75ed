#include "mapping/dead_reckoning_mapper.h"

namespace contextslam::mapping {

void DeadReckoningMapper::AddFrame(const frontend::SensorFrame& frame) {
  InsertScan(frame.odometry.pose, frame.scan, insertion_, &result_.grid);
  result_.trajectory.push_back({frame.timestamp_s, frame.odometry.pose});
}

MappingResult MapByDeadReckoning(const std::vector<frontend::SensorFrame>& frames,
                                 const OccupancyGridOptions& grid_options,
                                 const ScanInsertionOptions& insertion_options, const ProgressCallback& progress) {
  DeadReckoningMapper mapper(grid_options, insertion_options);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    mapper.AddFrame(frames[i]);
    if (progress) progress(i + 1, frames.size());
  }
  return mapper.result();
}

}  // namespace contextslam::mapping
