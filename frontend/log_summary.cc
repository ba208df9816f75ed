#include "frontend/log_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <map>

#include "frontend/carmen_log_reader.h"
#include "frontend/log_format.h"

namespace contextslam::frontend {
namespace {

Result<LogSummary> SummarizeCarmenLog(const std::string& path) {
  CarmenReadOptions options;
  options.file_order = true;  // a summary of what the file holds, in its order
  const Result<CarmenLog> log = ReadCarmenLog(path, options);
  if (!log) return log.error();
  LogSummary summary;
  summary.format = "CARMEN log";
  std::map<std::string, LogSummary::Stream> streams;
  std::map<std::string, bool> described;
  bool first = true;
  for (const CarmenMessage& message : log.value().messages) {
    const std::string name = MessageName(message);
    const double t = MessageTime(message);
    LogSummary::Stream& stream = streams[name];
    if (stream.count++ == 0) {
      stream.name = name;
      stream.first_s = stream.last_s = t;
    }
    stream.first_s = std::min(stream.first_s, t);
    stream.last_s = std::max(stream.last_s, t);
    summary.start_s = first ? t : std::min(summary.start_s, t);
    summary.end_s = first ? t : std::max(summary.end_s, t);
    first = false;
    const auto* laser = std::get_if<CarmenLaser>(&message);
    if (laser == nullptr || described[name]) continue;
    described[name] = true;
    const LaserScan& scan = laser->scan;
    summary.lasers.push_back(
        {name, "", scan.size(), scan.angle_min_rad, scan.angle_increment_rad, scan.range_min_m, scan.range_max_m});
  }
  for (auto& [name, stream] : streams) summary.streams.push_back(stream);
  return summary;
}

std::string Line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Line(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return std::string(buffer) + "\n";
}

}  // namespace

Result<LogSummary> SummarizeLog(const std::string& path) {
  const Result<LogFormat> format = DetectLogFormat(path);
  if (!format) return format.error();
  return format.value() == LogFormat::kRosBag ? SummarizeRosBag(path) : SummarizeCarmenLog(path);
}

std::string FormatLogSummary(const LogSummary& summary) {
  const double duration = summary.end_s - summary.start_s;
  std::string text = Line("format:   %s", summary.format.c_str());
  text += Line("start:    %.6f s", summary.start_s);
  text += Line("duration: %.3f s", duration);
  text += Line("%-22s %-24s %9s %10s", "stream", "type", "messages", "rate (Hz)");
  for (const auto& s : summary.streams) {
    const double span = s.last_s - s.first_s;
    const double rate = s.count > 1 && span > 0.0 ? static_cast<double>(s.count - 1) / span : 0.0;
    text += Line("%-22s %-24s %9zu %10.2f", s.name.c_str(), s.type.empty() ? "-" : s.type.c_str(), s.count, rate);
  }
  for (const auto& l : summary.lasers) {
    const double degrees = 180.0 / M_PI;
    const double angle_max = l.angle_min_rad + static_cast<double>(l.beams - 1) * l.angle_increment_rad;
    text +=
        Line("laser %s%s%s: %zu beams, %.4f to %.4f deg by %.6f deg (%.9g rad), ranges %.3g to %.6g m",
             l.stream.c_str(), l.frame.empty() ? "" : " frame ", l.frame.c_str(), l.beams, l.angle_min_rad * degrees,
             angle_max * degrees, l.angle_increment_rad * degrees, l.angle_increment_rad, l.range_min_m, l.range_max_m);
  }
  return text;
}

}  // namespace contextslam::frontend
