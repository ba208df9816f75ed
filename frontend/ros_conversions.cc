#include "frontend/ros_conversions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "frontend/pose2.h"

namespace contextslam::frontend {

RosStamp StampFromSeconds(double seconds) {
  // The shortest decimal that reads back to 'seconds', when it has at most nine decimals, is
  // the stamp that reads back to it (976052857.337284 gives 337284000 ns, not the binary
  // value's 337283969); longer ones are rounded to the nanosecond.
  char text[64];
  const auto printed = std::to_chars(text, text + sizeof text, seconds, std::chars_format::fixed);
  const std::string_view decimal(text, static_cast<std::size_t>(printed.ptr - text));
  const std::size_t point = decimal.find('.');
  const std::string_view digits = point == std::string_view::npos ? std::string_view() : decimal.substr(point + 1);
  std::uint64_t sec = 0;
  std::uint64_t nsec = 0;
  if (printed.ec == std::errc() && digits.size() <= 9) {
    std::from_chars(decimal.data(), decimal.data() + std::min(point, decimal.size()), sec);
    for (std::size_t i = 0; i < 9; ++i) nsec = nsec * 10 + (i < digits.size() ? digits[i] - '0' : 0);
  } else {
    const double whole = std::floor(seconds);
    sec = static_cast<std::uint64_t>(whole);
    nsec = static_cast<std::uint64_t>(std::llround((seconds - whole) * 1e9));  // the difference is exact
    if (nsec >= 1000000000u) {
      ++sec;
      nsec -= 1000000000u;
    }
  }
  return {static_cast<std::uint32_t>(sec), static_cast<std::uint32_t>(nsec)};
}

double SecondsFromStamp(std::uint32_t sec, std::uint32_t nsec) {
  char text[32];
  const int length =
      std::snprintf(text, sizeof text, "%u.%09u", static_cast<unsigned>(sec), static_cast<unsigned>(nsec));
  double seconds = 0.0;
  std::from_chars(text, text + length, seconds);
  return seconds;
}

double DoubleFromFloatDecimal(float value) {
  if (!std::isfinite(value)) return static_cast<double>(value);
  char text[32];
  const auto printed = std::to_chars(text, text + sizeof text, value);
  double result = 0.0;
  std::from_chars(text, printed.ptr, result);
  return result;
}

double YawFromQuaternion(double x, double y, double z, double w) {
  // A rotation about z alone (what a planar robot writes) by the half angle: better conditioned
  // than the general formula, whose 1 - 2z² cancels near ±90°.
  if (x == 0.0 && y == 0.0) return NormalizeAngle(2.0 * std::atan2(z, w));
  return NormalizeAngle(std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)));
}

PlanarQuaternion QuaternionFromYaw(double yaw_rad) {
  const double target = NormalizeAngle(yaw_rad);
  const PlanarQuaternion nearest{std::sin(0.5 * target), std::cos(0.5 * target)};
  // Nudge z and w by up to kSteps units in the last place each, closest candidates first.
  constexpr int kSteps = 4;
  for (int radius = 0; radius <= 2 * kSteps; ++radius) {
    for (int dz = -kSteps; dz <= kSteps; ++dz) {
      const int dw_magnitude = radius - std::abs(dz);
      if (dw_magnitude < 0 || dw_magnitude > kSteps) continue;
      for (const int dw : {dw_magnitude, -dw_magnitude}) {
        PlanarQuaternion q = nearest;
        for (int i = 0; i < std::abs(dz); ++i) q.z = std::nextafter(q.z, dz > 0 ? 2.0 : -2.0);
        for (int i = 0; i < std::abs(dw); ++i) q.w = std::nextafter(q.w, dw > 0 ? 2.0 : -2.0);
        if (YawFromQuaternion(0.0, 0.0, q.z, q.w) == target) return q;
        if (dw == 0) break;
      }
    }
  }
  return nearest;
}

}  // namespace contextslam::frontend
