#pragma once

#include <string>
#include <vector>

#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"
#include "frontend/ros_bag_reader.h"
#include "frontend/sensor_frame.h"

namespace contextslam::pipeline {

// The frames a session is fed from a log: a CARMEN log (plain or .gz) or a ROS 1 bag, told apart
// by content; the log read with 'options' (a bag also with 'topics'), its scans turned into
// frames. An error when the log cannot be read or holds no laser scan. 'report' receives what
// reading found (counts, bad lines, time-order quirks).
frontend::Result<std::vector<frontend::SensorFrame>> ReadLogFrames(const std::string& path,
                                                                   const frontend::CarmenReadOptions& options,
                                                                   frontend::CarmenReadReport* report,
                                                                   const frontend::BagTopicOptions& topics = {});

}  // namespace contextslam::pipeline
