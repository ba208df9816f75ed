#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "frontend/carmen_log.h"

namespace contextslam::frontend {

// How raw laser fields become a LaserScan.
struct LaserReadingOptions {
  // Ranges at or beyond this are no-returns, whatever the log says. 0: as the log says, which
  // is the message's own maximum range (ROBOTLASER1, RAWLASER) or, for the lasers that carry
  // none (FLASER, RLASER), the value the log writes for a missing return (see
  // DetectNoReturnRange): the classic logs write 81.83 (Intel) or 81.91 (FR079), others 50, and
  // a large building has real returns beyond 40 m.
  double max_range_m = 0.0;
  // Ranges below this carry no information (some lasers report 0 for a failed reading).
  double min_range_m = 0.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// The range a log writes for a missing return, from its scans' ranges: the value most often
// the largest of a scan, when it is so in at least 5 % of the scans and at most one reading in a
// thousand lies beyond it (a value a stationary robot's scans repeat is not above the rest).
// Infinity when there is none: every reading is then a return.
double DetectNoReturnRange(const std::vector<const std::vector<float>*>& scans);

// The fields of 'line', split at spaces and tabs.
std::vector<std::string_view> SplitFields(std::string_view line);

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
