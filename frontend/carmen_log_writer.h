#pragma once

#include <string>

#include "frontend/carmen_log.h"
#include "frontend/input_error.h"

namespace contextslam::frontend {

// The CARMEN text of 'log': a header comment, PARAM lines, then every message in its order.
// Numbers are written in the shortest form that reads back to the same value, so
// ParseCarmenLog(WriteCarmenLog(log)) gives back the same data.
std::string FormatCarmenLog(const CarmenLog& log);

// One message as its CARMEN line, without the newline.
std::string FormatCarmenMessage(const CarmenMessage& message);

// Writes FormatCarmenLog(log) to 'path' atomically (gzip-compressed when it ends in ".gz").
Result<bool> WriteCarmenLog(const std::string& path, const CarmenLog& log);

}  // namespace contextslam::frontend
