#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "frontend/carmen_log.h"

namespace contextslam::frontend::perception {

// Copies the CARMEN log text 'log_text' line for line to 'write', inserting a CONTEXT line for
// each of 'frames' just before the first line stamped later than it, walking the log in its own
// order. Every line's text is kept: comments, PARAM lines, and message types contextslam does
// not read (their stamp is their third field from the end, as CARMEN writes every message).
// Each line ends in '\n' (a lone '\r' line end becomes one, a last line gets one; a "\r\n"
// line keeps its '\r'). Stamps with an empty host take the host of the log's first message.
void MergeContextLines(std::string_view log_text, std::vector<CarmenContext> frames,
                       const std::function<void(std::string_view)>& write);

}  // namespace contextslam::frontend::perception
