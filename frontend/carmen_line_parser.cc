#include "frontend/carmen_line_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "frontend/percent_encoding.h"
#include "frontend/quoted_token.h"

namespace contextslam::frontend {

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

namespace {

// No laser has anywhere near this many beams; a larger count is a corrupt line, and allocating
// for it would be a way to crash the reader.
constexpr long kMaxReadings = 100000;
constexpr long kMaxContextDetections = 10000;
// Magnitudes beyond which a number is a corrupt field, not a measurement: far beyond any real
// log, and small enough that the arithmetic on them (map extents, cell indices, time steps)
// stays exact and finite.
constexpr double kMaxCoordinateM = 1e6;       // poses: 1000 km from the log's origin
constexpr double kMaxHeadingRad = 1e4;        // unwrapped headings of long runs stay far below
constexpr double kMaxRangeM = 1e5;            // laser ranges and maximum ranges
constexpr double kMaxContextDistanceM = 1e3;  // a text read by a camera, from the robot
constexpr double kMaxLaserOffsetM = 10.0;     // a laser mounted on the robot, from its centre
constexpr double kMaxTimestampS = 1e11;       // about 3000 years after 1970

struct LineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string Magnitude(double bound) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", bound);
  return buffer;
}

bool IsMessageName(std::string_view word) {
  if (word.empty() || word[0] < 'A' || word[0] > 'Z') return false;
  for (const char c : word) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

// The message contextslam reads whose name begins with 'word' and is longer, or "": a line cut
// short inside its first word ("FLA") is truncated, not a message of another type.
std::string_view KnownNameStartingWith(std::string_view word) {
  for (const std::string_view known :
       {"ODOM", "FLASER", "RLASER", "ROBOTLASER1", "RAWLASER1", "TRUEPOS", "CONTEXT", "PARAM"}) {
    if (known.size() > word.size() && known.substr(0, word.size()) == word) return known;
  }
  return {};
}

// Reads the fields of one message in order, naming each field in its errors.
class FieldCursor {
 public:
  FieldCursor(const std::vector<std::string_view>& fields, std::string_view name) : fields_(fields), name_(name) {}

  std::size_t Remaining() const { return fields_.size() - next_; }

  // Fails unless exactly 'count' fields are left: fewer is a truncated line.
  void ExpectRemaining(std::size_t count, std::string_view what) const {
    if (Remaining() < count) {
      throw LineError(std::string(name_) + " line is truncated: " + std::to_string(count) + " more fields expected (" +
                      std::string(what) + "), " + std::to_string(Remaining()) + " found");
    }
    if (Remaining() > count) {
      throw LineError(std::string(name_) + " line has " + std::to_string(Remaining() - count) +
                      " fields too many after the readings (" + std::string(what) +
                      "): the reading count does not match");
    }
  }

  // Fails when fewer than 'count' fields are left.
  void ExpectAtLeast(std::size_t count, std::string_view what) const {
    if (Remaining() < count) {
      throw LineError(std::string(name_) + " line is truncated: " + std::to_string(count) + " more fields expected (" +
                      std::string(what) + "), " + std::to_string(Remaining()) + " found");
    }
  }

  std::string_view Token(std::string_view what) {
    ExpectAtLeast(1, what);
    return fields_[next_++];
  }

  double Double(std::string_view what) {
    const std::string_view token = Token(what);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      throw LineError(std::string(name_) + " field " + std::to_string(next_) + " (" + std::string(what) +
                      ") is not a number: " + QuotedToken(token));
    }
    if (!std::isfinite(value)) {
      throw LineError(std::string(name_) + " field " + std::to_string(next_) + " (" + std::string(what) +
                      ") is not finite: " + QuotedToken(token));
    }
    return value;
  }

  // A number of magnitude at most 'bound'.
  double Bounded(std::string_view what, double bound) {
    const double value = Double(what);
    if (std::abs(value) > bound) {
      throw LineError(std::string(name_) + " field " + std::to_string(next_) + " (" + std::string(what) + ") " +
                      QuotedToken(fields_[next_ - 1]) + " is implausible: beyond " + Magnitude(bound));
    }
    return value;
  }

  long Integer(std::string_view what) {
    const std::string_view token = Token(what);
    long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      throw LineError(std::string(name_) + " field " + std::to_string(next_) + " (" + std::string(what) +
                      ") is not an integer: " + QuotedToken(token));
    }
    return value;
  }

  long Count(std::string_view what, long max_count) {
    const long count = Integer(what);
    if (count < 0 || count > max_count) {
      throw LineError(std::string(name_) + " " + std::string(what) + " " + std::to_string(count) +
                      " is absurd (allowed 0.." + std::to_string(max_count) + ")");
    }
    return count;
  }

  // 'count' ranges; NaN, inf and negative ranges are errors.
  std::vector<float> Ranges(long count) {
    ExpectAtLeast(static_cast<std::size_t>(count), "range readings");
    std::vector<float> ranges(static_cast<std::size_t>(count));
    for (long i = 0; i < count; ++i) {
      const std::string_view token = fields_[next_];
      double value = 0.0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
      const bool numeric = ec == std::errc() && end == token.data() + token.size();
      if (!numeric || !std::isfinite(value) || value < 0.0 || value > kMaxRangeM) {
        throw LineError(std::string(name_) + " reading " + std::to_string(i) + " is " + QuotedToken(token) +
                        ": ranges must be finite, non-negative numbers up to " + Magnitude(kMaxRangeM));
      }
      ranges[static_cast<std::size_t>(i)] = static_cast<float>(value);
      ++next_;
    }
    return ranges;
  }

  Pose2 Pose(std::string_view what) {
    const double x = Bounded(what, kMaxCoordinateM);
    const double y = Bounded(what, kMaxCoordinateM);
    const double theta = Bounded(what, kMaxHeadingRad);
    return {x, y, theta};
  }

  MessageStamp Stamp() {
    MessageStamp stamp;
    stamp.timestamp_s = Bounded("ipc_timestamp", kMaxTimestampS);
    stamp.host = std::string(Token("ipc_hostname"));
    stamp.logger_timestamp_s = Bounded("logger_timestamp", kMaxTimestampS);
    return stamp;
  }

 private:
  const std::vector<std::string_view>& fields_;
  std::string_view name_;
  std::size_t next_ = 1;  // field 0 is the message name
};

// A laser without a maximum of its own gets infinity here, until the whole log is read
// (DetectNoReturnRange).
void SetRangeLimits(LaserScan& scan, double message_max_range_m, const LaserReadingOptions& options) {
  scan.range_min_m = options.min_range_m;
  if (options.max_range_m > 0.0) {
    scan.range_max_m = options.max_range_m;
  } else {
    // A positive maximum in the message (ROBOTLASER1, RAWLASER) is the sensor's own limit.
    scan.range_max_m = message_max_range_m > 0.0 ? message_max_range_m : std::numeric_limits<double>::infinity();
  }
}

CarmenOdometry ParseOdometry(FieldCursor& f) {
  f.ExpectRemaining(9, "x y theta tv rv accel timestamp host logger_timestamp");
  CarmenOdometry m;
  m.odometry.pose = f.Pose("x y theta");
  m.odometry.tv_mps = f.Double("tv");
  m.odometry.rv_radps = f.Double("rv");
  m.accel = f.Double("accel");
  m.stamp = f.Stamp();
  m.odometry.timestamp_s = m.stamp.timestamp_s;
  return m;
}

// FLASER / RLASER num_readings [ranges] x y theta odom_x odom_y odom_theta stamp
CarmenLaser ParseOldLaser(FieldCursor& f, LaserMessageType type, const LaserReadingOptions& options) {
  CarmenLaser m;
  m.type = type;
  const long n = f.Count("num_readings", kMaxReadings);
  if (n == 0) throw LineError("laser line has no readings");
  f.ExpectAtLeast(static_cast<std::size_t>(n) + 9, "readings, two poses, stamp");
  m.scan.ranges_m = f.Ranges(n);
  f.ExpectRemaining(9, "x y theta odom_x odom_y odom_theta timestamp host logger_timestamp");
  m.recorded_laser_pose = f.Pose("x y theta");
  m.robot_pose = f.Pose("odom_x odom_y odom_theta");
  m.stamp = f.Stamp();
  m.scan.timestamp_s = m.stamp.timestamp_s;
  m.scan.angle_increment_rad = M_PI / static_cast<double>(n);
  m.scan.angle_min_rad = -M_PI / 2.0;
  // A rear laser looks backwards: same beam layout, laser frame turned by pi on the robot.
  if (type == LaserMessageType::kRlaser) m.scan.laser_offset = Pose2(0.0, 0.0, M_PI);
  SetRangeLimits(m.scan, 0.0, options);
  return m;
}

// The part ROBOTLASER1 and RAWLASERk share: laser_type start_angle fov resolution max_range
// accuracy remission_mode num_readings [ranges] num_remissions [remissions]
void ParseNewLaserBody(FieldCursor& f, CarmenLaser& m, const LaserReadingOptions& options) {
  m.laser_type = static_cast<int>(f.Integer("laser_type"));
  m.scan.angle_min_rad = f.Bounded("start_angle", 2.0 * M_PI);
  f.Double("field_of_view");  // implied by start angle, resolution and count
  m.scan.angle_increment_rad = f.Bounded("angular_resolution", 2.0 * M_PI);
  m.recorded_max_range_m = f.Bounded("maximum_range", kMaxRangeM);
  m.accuracy = f.Double("accuracy");
  m.remission_mode = static_cast<int>(f.Integer("remission_mode"));
  const long n = f.Count("num_readings", kMaxReadings);
  if (n == 0) throw LineError("laser line has no readings");
  // A little over a full turn: resolutions are printed rounded.
  if (std::abs(m.scan.angle_increment_rad) * static_cast<double>(n) > 2.0 * M_PI * 1.01) {
    throw LineError("laser line's " + std::to_string(n) + " readings at angular resolution " +
                    Magnitude(m.scan.angle_increment_rad) + " rad span more than a full turn");
  }
  m.scan.ranges_m = f.Ranges(n);
  const long num_remissions = f.Count("num_remissions", kMaxReadings);
  m.remissions.resize(static_cast<std::size_t>(num_remissions));
  for (auto& r : m.remissions) r = static_cast<float>(f.Bounded("remission", 1e30));
  SetRangeLimits(m.scan, m.recorded_max_range_m, options);
}

CarmenLaser ParseRobotLaser(FieldCursor& f, const LaserReadingOptions& options) {
  CarmenLaser m;
  m.type = LaserMessageType::kRobotLaser1;
  ParseNewLaserBody(f, m, options);
  f.ExpectRemaining(14, "laser pose, robot pose, tv rv, safety distances, turn axis, stamp");
  m.recorded_laser_pose = f.Pose("laser_pose");
  m.robot_pose = f.Pose("robot_pose");
  m.laser_tv = f.Double("laser_tv");
  m.laser_rv = f.Double("laser_rv");
  m.forward_safety_dist = f.Double("forward_safety_dist");
  m.side_safety_dist = f.Double("side_safety_dist");
  m.turn_axis = f.Double("turn_axis");
  m.stamp = f.Stamp();
  m.scan.timestamp_s = m.stamp.timestamp_s;
  m.scan.laser_offset = m.robot_pose.Between(m.recorded_laser_pose);
  if (std::hypot(m.scan.laser_offset.x_m, m.scan.laser_offset.y_m) > kMaxLaserOffsetM) {
    throw LineError(
        "ROBOTLASER1 laser pose is " + Magnitude(std::hypot(m.scan.laser_offset.x_m, m.scan.laser_offset.y_m)) +
        " m from the robot pose: implausible for a laser on the robot (at most " + Magnitude(kMaxLaserOffsetM) + " m)");
  }
  return m;
}

CarmenLaser ParseRawLaser(FieldCursor& f, int id, const LaserReadingOptions& options) {
  CarmenLaser m;
  m.type = LaserMessageType::kRawLaser;
  m.raw_laser_id = id;
  ParseNewLaserBody(f, m, options);
  f.ExpectRemaining(3, "timestamp host logger_timestamp");
  m.stamp = f.Stamp();
  m.scan.timestamp_s = m.stamp.timestamp_s;
  return m;
}

CarmenTruePose ParseTruePose(FieldCursor& f) {
  f.ExpectRemaining(9, "true pose, odom pose, timestamp host logger_timestamp");
  CarmenTruePose m;
  m.true_pose = f.Pose("true_x true_y true_theta");
  m.odom_pose = f.Pose("odom_x odom_y odom_theta");
  m.stamp = f.Stamp();
  return m;
}

// CONTEXT n text_1 x_1 y_1 z_1 ... text_n x_n y_n z_n stamp
CarmenContext ParseContext(FieldCursor& f) {
  CarmenContext m;
  const long n = f.Count("detection count", kMaxContextDetections);
  f.ExpectRemaining(static_cast<std::size_t>(n) * 4 + 3, "detections (text x y z), stamp");
  m.observations.resize(static_cast<std::size_t>(n));
  for (auto& o : m.observations) {
    const std::string_view token = f.Token("text");
    auto text = PercentDecode(token);
    if (!text) throw LineError("CONTEXT text " + QuotedToken(token) + " has a bad %-escape");
    o.text = std::move(*text);
    o.position_m.x() = f.Bounded("x", kMaxContextDistanceM);
    o.position_m.y() = f.Bounded("y", kMaxContextDistanceM);
    o.position_m.z() = f.Bounded("z", kMaxContextDistanceM);
  }
  m.stamp = f.Stamp();
  for (auto& o : m.observations) o.timestamp_s = m.stamp.timestamp_s;
  return m;
}

// PARAM name value [anything, usually timestamp host logger_timestamp]
CarmenParam ParseParam(FieldCursor& f) {
  CarmenParam m;
  m.name = std::string(f.Token("name"));
  m.value = std::string(f.Token("value"));
  while (f.Remaining() > 0) {
    if (!m.trailing.empty()) m.trailing += ' ';
    m.trailing += f.Token("trailing field");
  }
  return m;
}

}  // namespace

std::variant<ParsedLine, std::string> ParseCarmenLine(std::string_view line, const LaserReadingOptions& options) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  for (const char c : line) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && c != '\t') return std::string("line holds binary data (not a text log)");
  }
  ParsedLine parsed;
  const std::vector<std::string_view> fields = SplitFields(line);
  if (fields.empty()) return parsed;  // kBlank
  if (fields[0][0] == '#') {
    parsed.kind = ParsedLine::Kind::kComment;
    return parsed;
  }
  const std::string_view name = fields[0];
  if (!IsMessageName(name)) {
    return QuotedToken(name) + " is not a CARMEN message name";
  }
  parsed.name = std::string(name);
  parsed.kind = ParsedLine::Kind::kMessage;
  FieldCursor f(fields, name);
  try {
    if (name == "ODOM") {
      parsed.message = ParseOdometry(f);
    } else if (name == "FLASER") {
      parsed.message = ParseOldLaser(f, LaserMessageType::kFlaser, options);
    } else if (name == "RLASER") {
      parsed.message = ParseOldLaser(f, LaserMessageType::kRlaser, options);
    } else if (name == "ROBOTLASER1") {
      parsed.message = ParseRobotLaser(f, options);
    } else if (name.size() == 9 && name.substr(0, 8) == "RAWLASER" && name[8] >= '1' && name[8] <= '4') {
      parsed.message = ParseRawLaser(f, name[8] - '0', options);
    } else if (name == "TRUEPOS") {
      parsed.message = ParseTruePose(f);
    } else if (name == "CONTEXT") {
      parsed.message = ParseContext(f);
    } else if (name == "PARAM") {
      parsed.kind = ParsedLine::Kind::kParam;
      parsed.param = ParseParam(f);
    } else if (const std::string_view known = KnownNameStartingWith(name); !known.empty()) {
      return QuotedToken(name) + " is not a message name but the start of " + std::string(known) +
             ": the line is truncated";
    } else {
      parsed.kind = ParsedLine::Kind::kUnusedType;
      return parsed;
    }
  } catch (const LineError& e) {
    return std::string(e.what());
  }
  return parsed;
}

double DetectNoReturnRange(const std::vector<const std::vector<float>*>& scans) {
  std::map<float, std::size_t> largest_count;  // a scan's largest range → how many scans
  std::size_t readings = 0;
  for (const std::vector<float>* ranges : scans) {
    if (ranges->empty()) continue;
    ++largest_count[*std::max_element(ranges->begin(), ranges->end())];
    readings += ranges->size();
  }
  const double none = std::numeric_limits<double>::infinity();
  if (largest_count.empty()) return none;
  // The most frequent, the larger on a tie.
  auto mode = largest_count.begin();
  for (auto it = largest_count.begin(); it != largest_count.end(); ++it) {
    if (it->second >= mode->second) mode = it;
  }
  if (20 * mode->second < scans.size()) return none;
  std::size_t beyond = 0;
  for (const std::vector<float>* ranges : scans) {
    beyond += static_cast<std::size_t>(
        std::count_if(ranges->begin(), ranges->end(), [&](float r) { return r > mode->first; }));
  }
  return 1000 * beyond <= readings ? mode->first : none;
}

std::string LaserReadingOptions::Validate() const {
  if (!(max_range_m >= 0.0)) return "max_range_m must not be negative (0: from the log)";
  if (max_range_m > 0.0 && !(max_range_m > min_range_m)) return "max_range_m must exceed min_range_m";
  return "";
}

}  // namespace contextslam::frontend
