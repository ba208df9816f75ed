#include "frontend/trajectory_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "frontend/line_reader.h"

namespace contextslam::frontend {

std::string FormatTum(const std::vector<StampedPose>& trajectory) {
  std::string out;
  out.reserve(trajectory.size() * 96);
  char line[192];
  for (const StampedPose& p : trajectory) {
    const double half = 0.5 * p.pose.theta_rad;
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.timestamp_s, p.pose.x_m, p.pose.y_m,
                  std::sin(half), std::cos(half));
    out += line;
  }
  return out;
}

Result<std::vector<StampedPose>> ParseTum(std::string_view text, const std::string& name) {
  std::vector<StampedPose> trajectory;
  LineReader lines(text);
  std::string_view line;
  while (lines.Next(&line)) {
    const std::size_t line_number = lines.line_number();
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    double v[8];
    const char* p = line.data();
    const char* const stop = line.data() + line.size();
    for (int i = 0; i < 8; ++i) {
      while (p < stop && (*p == ' ' || *p == '\t')) ++p;
      const auto [next, ec] = std::from_chars(p, stop, v[i]);
      if (ec != std::errc() || !std::isfinite(v[i]) || (next != stop && *next != ' ' && *next != '\t')) {
        return InputError{name, line_number, "TUM line needs 8 numbers: timestamp x y z qx qy qz qw"};
      }
      p = next;
    }
    if (p != stop)
      return InputError{name, line_number, "TUM line has more than 8 columns: timestamp x y z qx qy qz qw"};
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    trajectory.push_back({v[0], Pose2(v[1], v[2], yaw)});
  }
  return trajectory;
}

}  // namespace contextslam::frontend
