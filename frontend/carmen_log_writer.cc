#include "frontend/carmen_log_writer.h"

#include <charconv>

#include "frontend/file_io.h"
#include "frontend/percent_encoding.h"

namespace contextslam::frontend {
namespace {

// Builds one line, fields separated by single spaces.
class LineBuilder {
 public:
  explicit LineBuilder(const std::string& name) : line_(name) {}

  LineBuilder& Add(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    line_ += ' ';
    line_.append(buffer, result.ptr);
    return *this;
  }
  LineBuilder& Add(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    line_ += ' ';
    line_.append(buffer, result.ptr);
    return *this;
  }
  LineBuilder& Add(long value) { return AddText(std::to_string(value)); }
  LineBuilder& Add(int value) { return AddText(std::to_string(value)); }
  LineBuilder& Add(std::size_t value) { return AddText(std::to_string(value)); }
  LineBuilder& AddText(const std::string& text) {
    line_ += ' ';
    line_ += text;
    return *this;
  }
  LineBuilder& Add(const Pose2& pose) { return Add(pose.x_m).Add(pose.y_m).Add(pose.theta_rad); }
  LineBuilder& Add(const MessageStamp& stamp) {
    return Add(stamp.timestamp_s).AddText(stamp.host.empty() ? "nohost" : stamp.host).Add(stamp.logger_timestamp_s);
  }
  LineBuilder& AddAll(const std::vector<float>& values) {
    for (const float v : values) Add(v);
    return *this;
  }
  std::string Take() { return std::move(line_); }

 private:
  std::string line_;
};

std::string FormatLaser(const CarmenLaser& m) {
  LineBuilder line(MessageName(m));
  switch (m.type) {
    case LaserMessageType::kFlaser:
    case LaserMessageType::kRlaser:
      line.Add(m.scan.size()).AddAll(m.scan.ranges_m).Add(m.recorded_laser_pose).Add(m.robot_pose);
      break;
    case LaserMessageType::kRobotLaser1:
    case LaserMessageType::kRawLaser: {
      const double fov = m.scan.angle_increment_rad * static_cast<double>(m.scan.size());
      line.Add(m.laser_type).Add(m.scan.angle_min_rad).Add(fov).Add(m.scan.angle_increment_rad);
      line.Add(m.recorded_max_range_m).Add(m.accuracy).Add(m.remission_mode);
      line.Add(m.scan.size()).AddAll(m.scan.ranges_m).Add(m.remissions.size()).AddAll(m.remissions);
      if (m.type == LaserMessageType::kRobotLaser1) {
        line.Add(m.recorded_laser_pose).Add(m.robot_pose).Add(m.laser_tv).Add(m.laser_rv);
        line.Add(m.forward_safety_dist).Add(m.side_safety_dist).Add(m.turn_axis);
      }
      break;
    }
  }
  return line.Add(m.stamp).Take();
}

struct MessageFormatter {
  std::string operator()(const CarmenLaser& m) const { return FormatLaser(m); }
  std::string operator()(const CarmenOdometry& m) const {
    return LineBuilder("ODOM")
        .Add(m.odometry.pose)
        .Add(m.odometry.tv_mps)
        .Add(m.odometry.rv_radps)
        .Add(m.accel)
        .Add(m.stamp)
        .Take();
  }
  std::string operator()(const CarmenTruePose& m) const {
    return LineBuilder("TRUEPOS").Add(m.true_pose).Add(m.odom_pose).Add(m.stamp).Take();
  }
  std::string operator()(const CarmenContext& m) const {
    LineBuilder line("CONTEXT");
    line.Add(m.observations.size());
    for (const auto& o : m.observations) {
      line.AddText(PercentEncode(o.text)).Add(o.position_m.x()).Add(o.position_m.y()).Add(o.position_m.z());
    }
    return line.Add(m.stamp).Take();
  }
};

// The header comment and the PARAM lines.
std::string FormatCarmenHeader(const CarmenLog& log) {
  std::string text =
      "# CARMEN Logfile\n"
      "# message_name [message contents] ipc_timestamp ipc_hostname logger_timestamp\n"
      "# CONTEXT n text_1 x_1 y_1 z_1 ... text_n x_n y_n z_n (robot frame, text %-encoded)\n";
  for (const auto& p : log.params) {
    LineBuilder line("PARAM");
    line.AddText(p.name).AddText(p.value);
    if (!p.trailing.empty()) line.AddText(p.trailing);
    text += line.Take();
    text += '\n';
  }
  return text;
}

}  // namespace

std::string FormatCarmenMessage(const CarmenMessage& message) { return std::visit(MessageFormatter{}, message); }

std::string FormatCarmenLog(const CarmenLog& log) {
  std::string text = FormatCarmenHeader(log);
  // Reserved from an estimate (a range takes about 5 characters, a line's other fields about
  // 150), so that a large log's text is not held twice over by the string's doubling growth.
  std::size_t estimate = text.size();
  for (const auto& m : log.messages) {
    const auto* laser = std::get_if<CarmenLaser>(&m);
    estimate += 150 + (laser == nullptr ? 0 : 6 * (laser->scan.size() + laser->remissions.size()));
  }
  text.reserve(estimate);
  for (const auto& m : log.messages) {
    text += FormatCarmenMessage(m);
    text += '\n';
  }
  return text;
}

Result<bool> WriteCarmenLog(const std::string& path, const CarmenLog& log) {
  // Written in pieces of about a megabyte: a large log's text is never held whole.
  AtomicFileWriter writer(path);
  std::string text = FormatCarmenHeader(log);
  for (const auto& m : log.messages) {
    text += FormatCarmenMessage(m);
    text += '\n';
    if (text.size() >= (1u << 20)) {
      writer.Write(text);
      text.clear();
    }
  }
  writer.Write(text);
  return writer.Commit();
}

}  // namespace contextslam::frontend
