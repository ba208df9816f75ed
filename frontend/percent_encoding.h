#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace contextslam::frontend {

// Context text travels in CARMEN lines as one space-free token (DESIGN.md, CONTEXT): '%' and
// every byte that is a space or control character are written as %XX (upper-case hex).
std::string PercentEncode(std::string_view text);

// The inverse of PercentEncode; nullopt when a '%' is not followed by two hex digits.
std::optional<std::string> PercentDecode(std::string_view token);

}  // namespace contextslam::frontend
