#include "frontend/carmen_log_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>

#include "frontend/file_io.h"
#include "frontend/line_reader.h"
#include "frontend/odometry_jumps.h"
#include "frontend/permutation.h"

namespace contextslam::frontend {
namespace {

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

// Gives every RAWLASER its robot pose, interpolated in time between the ODOM messages around it
// (held at the first/last ODOM outside their span).
std::optional<InputError> InterpolateRawLaserPoses(std::vector<CarmenMessage>& messages,
                                                   const std::vector<std::size_t>& lines, const std::string& name) {
  std::vector<const Odometry*> odometry;
  for (const auto& m : messages) {
    if (const auto* o = std::get_if<CarmenOdometry>(&m)) odometry.push_back(&o->odometry);
  }
  std::stable_sort(odometry.begin(), odometry.end(),
                   [](const Odometry* a, const Odometry* b) { return a->timestamp_s < b->timestamp_s; });
  for (std::size_t k = 0; k < messages.size(); ++k) {
    auto* laser = std::get_if<CarmenLaser>(&messages[k]);
    if (laser == nullptr || laser->type != LaserMessageType::kRawLaser) continue;
    if (odometry.empty()) {
      return InputError{name, lines[k], "RAWLASER has no pose and the log has no ODOM to take it from"};
    }
    const double t = laser->stamp.timestamp_s;
    const auto after = std::lower_bound(odometry.begin(), odometry.end(), t,
                                        [](const Odometry* o, double time) { return o->timestamp_s < time; });
    if (after == odometry.begin()) {
      laser->robot_pose = odometry.front()->pose;
    } else if (after == odometry.end()) {
      laser->robot_pose = odometry.back()->pose;
    } else {
      const Odometry& a = **(after - 1);
      const Odometry& b = **after;
      const double span = b.timestamp_s - a.timestamp_s;
      laser->robot_pose = Interpolate(a.pose, b.pose, span > 0.0 ? (t - a.timestamp_s) / span : 0.0);
    }
  }
  return std::nullopt;
}

// The lasers that carry no maximum range (FLASER, RLASER: infinity from the parser) get the
// value their log writes for a missing return, each laser its own.
void SetNoReturnRanges(std::vector<CarmenMessage>& messages) {
  for (const LaserMessageType type : {LaserMessageType::kFlaser, LaserMessageType::kRlaser}) {
    std::vector<CarmenLaser*> lasers;
    std::vector<const std::vector<float>*> ranges;
    for (CarmenMessage& message : messages) {
      auto* laser = std::get_if<CarmenLaser>(&message);
      if (laser == nullptr || laser->type != type || std::isfinite(laser->scan.range_max_m)) continue;
      lasers.push_back(laser);
      ranges.push_back(&laser->scan.ranges_m);
    }
    if (lasers.empty()) continue;
    const double no_return = DetectNoReturnRange(ranges);
    for (CarmenLaser* laser : lasers) laser->scan.range_max_m = no_return;
  }
}

}  // namespace

Result<CarmenLog> ParseCarmenLog(std::string_view text, const std::string& name, const CarmenReadOptions& options) {
  if (text.empty()) return InputError{name, 0, "file is empty"};
  if (text.find('\0') != std::string_view::npos) {
    return InputError{name, 0, "file holds binary data, not a CARMEN text log"};
  }
  CarmenLog log;
  CarmenReadReport& report = log.report;
  // Reserved from the line count: a log's messages are most of its memory, and doubling
  // growth would hold up to twice what is needed.
  std::vector<CarmenMessage>& messages = log.messages;
  std::vector<std::size_t> lines;
  const auto line_estimate = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  messages.reserve(line_estimate);
  lines.reserve(line_estimate);
  std::map<std::string, double> last_time_by_name;
  std::map<std::string, Pose2> last_pose_by_name;  // of the messages kept
  double newest_time = -std::numeric_limits<double>::infinity();

  // Returns an error to stop with, or nothing when the line may be skipped.
  auto bad_line = [&](std::size_t line, std::string reason) -> std::optional<InputError> {
    if (!options.skip_bad_lines) return InputError{name, line, std::move(reason)};
    report.bad_lines.push_back({line, std::move(reason)});
    return std::nullopt;
  };

  LineReader reader(text);
  std::string_view line;
  while (reader.Next(&line)) {
    const std::size_t line_number = reader.line_number();

    auto parsed_or_reason = ParseCarmenLine(line, options.laser);
    if (auto* reason = std::get_if<std::string>(&parsed_or_reason)) {
      if (auto error = bad_line(line_number, std::move(*reason))) return *error;
      continue;
    }
    ParsedLine& parsed = std::get<ParsedLine>(parsed_or_reason);
    switch (parsed.kind) {
      case ParsedLine::Kind::kBlank:
        ++report.blank_lines;
        continue;
      case ParsedLine::Kind::kComment:
        ++report.comment_lines;
        continue;
      case ParsedLine::Kind::kUnusedType:
        ++report.skipped_types[parsed.name];
        continue;
      case ParsedLine::Kind::kParam:
        ++report.message_counts[parsed.name];
        log.params.push_back(std::move(parsed.param));
        continue;
      case ParsedLine::Kind::kMessage:
        break;
    }

    const double time = MessageTime(parsed.message);
    if (!options.file_order && time < newest_time - options.reorder_window_s) {
      if (auto error = bad_line(line_number, "timestamp is " + Seconds(newest_time - time) +
                                                 " s older than an earlier line, beyond the " +
                                                 Seconds(options.reorder_window_s) + " s reorder window")) {
        return *error;
      }
      continue;
    }
    const auto last = last_time_by_name.find(parsed.name);
    if (last != last_time_by_name.end() && time < last->second) {
      const double step = last->second - time;
      if (options.strict) {
        if (auto error =
                bad_line(line_number, parsed.name + " timestamp goes back by " + Seconds(step) + " s (--strict)")) {
          return *error;
        }
        continue;
      }
      ++report.backward_jumps[parsed.name];
      double& largest = report.max_backward_jump_s[parsed.name];
      largest = std::max(largest, step);
    }
    if (const Pose2* pose = CarriedOdometryPose(parsed.message)) {
      const auto last_pose = last_pose_by_name.find(parsed.name);
      if (last_pose != last_pose_by_name.end()) {
        const double jump = std::hypot(pose->x_m - last_pose->second.x_m, pose->y_m - last_pose->second.y_m);
        if (std::string reason = OdometryJumpReason(parsed.name, "", jump, options.max_odometry_jump_m);
            !reason.empty()) {
          if (auto error = bad_line(line_number, std::move(reason))) return *error;
          continue;
        }
      }
      last_pose_by_name[parsed.name] = *pose;
    }
    last_time_by_name[parsed.name] = time;
    newest_time = std::max(newest_time, time);
    ++report.message_counts[parsed.name];
    messages.push_back(std::move(parsed.message));
    lines.push_back(line_number);
  }
  report.lines = reader.line_number();

  if (messages.empty()) {
    return InputError{
        name, 0,
        report.bad_lines.empty() ? "holds no ODOM, laser, TRUEPOS or CONTEXT message" : "every message line is bad"};
  }

  if (auto error = InterpolateRawLaserPoses(messages, lines, name)) return *error;
  if (options.laser.max_range_m == 0.0) SetNoReturnRanges(messages);
  if (!options.file_order) {
    // Every message is within the window of all that came before it, so a stable sort gives
    // what a bounded reorder buffer would emit: time order, ties in file order.
    std::vector<std::size_t> order(messages.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return MessageTime(messages[a]) < MessageTime(messages[b]); });
    for (std::size_t i = 0; i < order.size(); ++i) report.reordered_messages += order[i] != i;
    ApplyPermutation(order, messages);
  }
  return log;
}

Result<CarmenLog> ReadCarmenLog(const std::string& path, const CarmenReadOptions& options) {
  Result<std::string> text = ReadWholeFile(path);
  if (!text) return text.error();
  return ParseCarmenLog(text.value(), path, options);
}

std::string CarmenReadOptions::Validate() const {
  if (std::string invalid = laser.Validate(); !invalid.empty()) return "laser." + invalid;
  if (!(reorder_window_s >= 0.0)) return "reorder_window_s must not be negative";
  if (!(max_odometry_jump_m > 0.0)) return "max_odometry_jump_m must be positive";
  return "";
}

}  // namespace contextslam::frontend
