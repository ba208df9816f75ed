#pragma once

#include <string>
#include <string_view>
#include <variant>

#include "frontend/carmen_log.h"

namespace contextslam::frontend {

// How raw laser fields become a LaserScan.
struct LaserReadingOptions {
  // Ranges at or beyond this are no-returns. The classic logs mark a missing return with a value
  // above 80 m (81.83 Intel, 81.91 FR079), others with 50 m; no indoor reading comes near 40 m.
  double max_range_m = 40.0;
  // Ranges below this carry no information (some lasers report 0 for a failed reading).
  double min_range_m = 0.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// One line of a CARMEN log, classified.
struct ParsedLine {
  enum class Kind { kBlank, kComment, kMessage, kParam, kUnusedType };
  Kind kind = Kind::kBlank;
  std::string name;       // message name for kMessage, kParam and kUnusedType
  CarmenMessage message;  // for kMessage
  CarmenParam param;      // for kParam
};

// Parses 'line' (without its newline). Returns the reason as a string when the line is bad:
// truncated, a wrong or absurd reading count, a non-numeric field, a NaN/inf/negative range,
// a first word that is not a message name, or binary data.
std::variant<ParsedLine, std::string> ParseCarmenLine(std::string_view line, const LaserReadingOptions& options);

}  // namespace contextslam::frontend
