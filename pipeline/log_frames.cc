#include "pipeline/log_frames.h"

#include <utility>

#include "frontend/log_format.h"
#include "frontend/sensor_frames.h"

namespace contextslam::pipeline {

frontend::Result<std::vector<frontend::SensorFrame>> ReadLogFrames(const std::string& path,
                                                                   const frontend::CarmenReadOptions& options,
                                                                   frontend::CarmenReadReport* report,
                                                                   const frontend::BagTopicOptions& topics) {
  auto log = frontend::ReadLog(path, options, topics);
  if (!log) return log.error();
  *report = log.value().report;
  std::vector<frontend::SensorFrame> frames = frontend::BuildSensorFrames(std::move(log.value()));
  if (frames.empty()) return frontend::InputError{path, 0, "holds no laser scan to map"};
  return frames;
}

}  // namespace contextslam::pipeline
