#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace contextslam::frontend {

// A token of an input file as an error message quotes it: in single quotes, and cut after 80
// characters (with the full length) so that a corrupt megabyte-long token does not become a
// megabyte-long message.
inline std::string QuotedToken(std::string_view token) {
  constexpr std::size_t kMaxQuoted = 80;
  if (token.size() <= kMaxQuoted) return "'" + std::string(token) + "'";
  return "'" + std::string(token.substr(0, kMaxQuoted)) + "...' (" + std::to_string(token.size()) + " characters)";
}

}  // namespace contextslam::frontend
