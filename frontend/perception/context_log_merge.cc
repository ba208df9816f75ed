#include "frontend/perception/context_log_merge.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <variant>

#include "frontend/carmen_line_parser.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/line_reader.h"

namespace contextslam::frontend::perception {
namespace {

// A message line's stamp and host: "... ipc_timestamp ipc_hostname logger_timestamp".
struct LineStamp {
  double timestamp_s = 0.0;
  std::string host;
};

std::optional<LineStamp> StampOf(std::string_view line) {
  const auto parsed = ParseCarmenLine(line, LaserReadingOptions{});
  const auto* ok = std::get_if<ParsedLine>(&parsed);
  if (ok != nullptr && ok->kind == ParsedLine::Kind::kMessage) {
    return LineStamp{MessageTime(ok->message), std::visit([](const auto& m) { return m.stamp.host; }, ok->message)};
  }
  if (ok == nullptr || ok->kind != ParsedLine::Kind::kUnusedType) return std::nullopt;
  const auto fields = SplitFields(line);
  if (fields.size() < 4) return std::nullopt;
  const std::string_view time = fields[fields.size() - 3];
  LineStamp stamp;
  const auto [end, error] = std::from_chars(time.data(), time.data() + time.size(), stamp.timestamp_s);
  if (error != std::errc() || end != time.data() + time.size() || !std::isfinite(stamp.timestamp_s)) {
    return std::nullopt;
  }
  stamp.host = std::string(fields[fields.size() - 2]);
  return stamp;
}

}  // namespace

void MergeContextLines(std::string_view log_text, std::vector<CarmenContext> frames,
                       const std::function<void(std::string_view)>& write) {
  std::stable_sort(frames.begin(), frames.end(), [](const CarmenContext& a, const CarmenContext& b) {
    return a.stamp.timestamp_s < b.stamp.timestamp_s;
  });
  std::string host;
  {
    LineReader lines(log_text);
    std::string_view line;
    while (host.empty() && lines.Next(&line)) {
      if (const auto stamp = StampOf(line)) host = stamp->host;
    }
  }
  if (host.empty()) host = "nohost";
  std::size_t next = 0;
  const auto write_frame = [&](CarmenContext& frame) {
    if (frame.stamp.host.empty()) frame.stamp.host = host;
    write(FormatCarmenMessage(frame) + '\n');
  };
  LineReader lines(log_text);
  std::string_view line;
  while (lines.Next(&line)) {
    if (const auto stamp = StampOf(line)) {
      while (next < frames.size() && frames[next].stamp.timestamp_s < stamp->timestamp_s) write_frame(frames[next++]);
    }
    write(line);
    write("\n");
  }
  while (next < frames.size()) write_frame(frames[next++]);
}

}  // namespace contextslam::frontend::perception
