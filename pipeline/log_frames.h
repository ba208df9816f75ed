#pragma once

#include <string>
#include <vector>

#include "frontend/carmen_log_reader.h"
#include "frontend/input_error.h"
#include "frontend/sensor_frame.h"

namespace contextslam::pipeline {

// The frames a session is fed from a CARMEN log (plain or .gz): the log read with 'options', its
// scans turned into frames. An error when the log cannot be read or holds no laser scan.
// 'report' receives what reading found (counts, bad lines, time-order quirks).
frontend::Result<std::vector<frontend::SensorFrame>> ReadLogFrames(const std::string& path,
                                                                   const frontend::CarmenReadOptions& options,
                                                                   frontend::CarmenReadReport* report);

}  // namespace contextslam::pipeline
