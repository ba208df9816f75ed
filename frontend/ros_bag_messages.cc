#include "frontend/ros_bag_messages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "frontend/carmen_line_parser.h"
#include "frontend/ros_bag_fields.h"

namespace contextslam::frontend::ros_bag {
namespace {

// The beams of 'scan' in the scan model's terms: invalid readings (NaN, -inf, below range_min)
// become 0, +inf becomes a no-return at range_max.
std::vector<float> Ranges(const sensor_msgs::LaserScan& scan) {
  std::vector<float> ranges(scan.ranges.begin(), scan.ranges.end());
  for (float& r : ranges) {
    if (std::isnan(r) || r < scan.range_min) {
      r = 0.0f;
    } else if (std::isinf(r)) {
      r = std::isfinite(scan.range_max) ? scan.range_max : std::numeric_limits<float>::max();
    }
  }
  return ranges;
}

// Beam i at -90° + i·180°/N, as FLASER lines imply.
bool HasFlaserLayout(const sensor_msgs::LaserScan& scan) {
  const auto n = static_cast<double>(scan.ranges.size());
  return scan.angle_min == static_cast<float>(-M_PI / 2.0) && scan.angle_increment == static_cast<float>(M_PI / n);
}

}  // namespace

MessageStamp StampOf(const rosbag::MessageInstance& m, double header_time_s) {
  MessageStamp stamp;
  stamp.timestamp_s = header_time_s;
  std::string caller = m.getCallerId();
  if (!caller.empty() && caller.front() == '/') caller.erase(0, 1);
  if (!caller.empty()) stamp.host = caller;
  // The record time is when the recorder logged the message, as CARMEN's logger_timestamp is.
  // A bag cannot record a time of 0 (ros::TIME_MIN is 1 ns), so that stands for the stamp too.
  const ros::Time& recorded = m.getTime();
  const RosStamp header = StampFromSeconds(header_time_s);
  const bool same = (recorded.sec == header.sec && recorded.nsec == header.nsec) ||
                    (recorded == ros::TIME_MIN && header.sec == 0 && header.nsec == 0);
  stamp.logger_timestamp_s = same ? header_time_s : Seconds(recorded);
  return stamp;
}

CarmenLaser LaserOf(const sensor_msgs::LaserScan& scan, const MessageStamp& stamp, const CarmenReadOptions& options) {
  CarmenLaser laser;
  laser.stamp = stamp;
  laser.scan.timestamp_s = stamp.timestamp_s;
  laser.scan.ranges_m = Ranges(scan);
  const std::size_t n = scan.ranges.size();
  if (HasFlaserLayout(scan)) {
    laser.type = LaserMessageType::kFlaser;
    laser.scan.angle_min_rad = -M_PI / 2.0;
    laser.scan.angle_increment_rad = M_PI / static_cast<double>(n);
  } else {
    laser.type = LaserMessageType::kRobotLaser1;
    laser.scan.angle_min_rad = DoubleFromFloatDecimal(scan.angle_min);
    laser.scan.angle_increment_rad = DoubleFromFloatDecimal(scan.angle_increment);
    // The increment is float32 in the message; the span from angle_min to angle_max, both short
    // decimals, gives back a double increment such as 4.712 / 270 where it agrees.
    if (n > 1) {
      const double spread =
          (DoubleFromFloatDecimal(scan.angle_max) - laser.scan.angle_min_rad) / static_cast<double>(n - 1);
      if (static_cast<float>(spread) == scan.angle_increment) laser.scan.angle_increment_rad = spread;
    }
  }
  laser.recorded_max_range_m = DoubleFromFloatDecimal(scan.range_max);
  laser.scan.range_max_m = options.laser.max_range_m > 0.0 ? options.laser.max_range_m : laser.recorded_max_range_m;
  laser.scan.range_min_m = std::max(DoubleFromFloatDecimal(scan.range_min), options.laser.min_range_m);
  // A reading of 0 marks an invalid beam; it must stay below range_min.
  if (laser.scan.range_min_m <= 0.0) laser.scan.range_min_m = std::numeric_limits<float>::denorm_min();
  if (scan.intensities.size() == n) laser.remissions.assign(scan.intensities.begin(), scan.intensities.end());
  return laser;
}

// A ROBOTLASER1's constants, when the bag was written from one (see kCarmenLaserField).
void ReadLaserConstants(const rosbag::MessageInstance& m, CarmenLaser& laser) {
  const auto header = m.getConnectionHeader();
  if (!header) return;
  const auto field = header->find(kCarmenLaserField);
  if (field == header->end()) return;
  std::istringstream values(field->second);
  double laser_type = 0.0, remission_mode = 0.0;
  if (values >> laser_type >> laser.accuracy >> remission_mode >> laser.forward_safety_dist >> laser.side_safety_dist >>
      laser.turn_axis) {
    laser.type = LaserMessageType::kRobotLaser1;
    laser.laser_type = static_cast<int>(laser_type);
    laser.remission_mode = static_cast<int>(remission_mode);
  }
}

// The CONTEXT message a /context string holds: "n text_1 x_1 y_1 z_1 ... [timestamp host
// logger_timestamp]"; without the stamp, the message's record time stands for it.
CarmenContext ContextOf(const std::string& payload, const rosbag::MessageInstance& m, const std::string& topic) {
  std::istringstream words(payload);
  std::size_t fields = 0;
  std::string word;
  std::string first;
  while (words >> word) {
    if (fields++ == 0) first = word;
  }
  std::size_t n = 0;
  const auto parsed = std::from_chars(first.data(), first.data() + first.size(), n);
  const double record_s = Seconds(m.getTime());
  if (parsed.ec != std::errc() || (fields != 4 * n + 1 && fields != 4 * n + 4)) {
    throw BagError{At(topic, record_s) + "not a CONTEXT payload (n, then text x y z for each of the n)"};
  }
  std::string line = "CONTEXT " + payload;
  if (fields == 4 * n + 1) {
    const MessageStamp stamp = StampOf(m, record_s);
    line += " " + Number(stamp.timestamp_s) + " " + stamp.host + " " + Number(stamp.logger_timestamp_s);
  }
  auto result = ParseCarmenLine(line, LaserReadingOptions{});
  if (auto* reason = std::get_if<std::string>(&result)) throw BagError{At(topic, record_s) + *reason};
  return std::get<CarmenContext>(std::get<ParsedLine>(result).message);
}

}  // namespace contextslam::frontend::ros_bag
