#pragma once

#include <cstddef>
#include <sstream>
#include <string>

namespace contextslam::eval {

// Whether a stream of 'rate_hz' messages is due at clock 't_s', 'count' messages having been
// sent: the simulators send the count-th message once the clock reaches count / rate.
inline bool Due(double t_s, std::size_t count, double rate_hz) {
  return t_s + 1e-9 >= static_cast<double>(count) / rate_hz;
}

// A number as a log's PARAM line writes it (the stream's shortest default form).
inline std::string ParamNumber(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace contextslam::eval
