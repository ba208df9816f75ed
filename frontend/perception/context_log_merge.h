#pragma once

#include <vector>

#include "frontend/carmen_log.h"

namespace contextslam::frontend::perception {

// Inserts the CONTEXT messages 'frames' into 'log' by timestamp: each goes just before the first
// message stamped later than it, walking the log in its own order (kept also where it is not
// monotonic). Stamps with an empty host take the host of the log's first message.
void MergeContextFrames(CarmenLog& log, std::vector<CarmenContext> frames);

}  // namespace contextslam::frontend::perception
