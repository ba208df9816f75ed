#include "frontend/ros_bag_writer.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <tuple>
#include <utility>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include "frontend/carmen_log_writer.h"
#include "frontend/ros_bag_fields.h"
#include "frontend/ros_conversions.h"

namespace contextslam::frontend {
namespace {

constexpr char kOdomFrame[] = "odom";
constexpr char kBaseFrame[] = "base_link";
constexpr char kWorldFrame[] = "world";

struct WriteError {
  std::string reason;
};

ros::Time RosTime(double seconds, const std::string& what) {
  if (!(seconds >= 0.0 && seconds < 4294967296.0)) {
    char text[32];
    const auto printed = std::to_chars(text, text + sizeof text, seconds);
    std::string reason = what + " at " + std::string(text, printed.ptr) + " s: a ROS time holds 0 to 2^32 s only";
    throw WriteError{std::move(reason)};
  }
  const RosStamp stamp = StampFromSeconds(seconds);
  return {stamp.sec, stamp.nsec};
}

// A bag cannot record a message at time 0 (ros::TIME_MIN is 1 ns).
ros::Time RecordTime(const MessageStamp& stamp, const std::string& what) {
  return std::max(RosTime(stamp.logger_timestamp_s, what), ros::TIME_MIN);
}

geometry_msgs::Quaternion Rotation(double yaw_rad) {
  const PlanarQuaternion q = QuaternionFromYaw(yaw_rad);
  geometry_msgs::Quaternion rotation;
  rotation.z = q.z;
  rotation.w = q.w;
  return rotation;
}

geometry_msgs::Pose PoseMessage(const Pose2& pose) {
  geometry_msgs::Pose message;
  message.position.x = pose.x_m;
  message.position.y = pose.y_m;
  message.orientation = Rotation(pose.theta_rad);
  return message;
}

geometry_msgs::TransformStamped Transform(const Pose2& pose, const ros::Time& stamp, const std::string& parent,
                                          const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.x_m;
  t.transform.translation.y = pose.y_m;
  t.transform.rotation = Rotation(pose.theta_rad);
  return t;
}

// Where each kind of laser goes.
struct LaserChannel {
  std::string topic;
  std::string frame;
};

LaserChannel ChannelOf(const CarmenLaser& laser) {
  if (laser.type == LaserMessageType::kRlaser) return {"/rear_scan", "rear_laser"};
  if (laser.type == LaserMessageType::kRawLaser && laser.raw_laser_id != 1) {
    const std::string k = std::to_string(laser.raw_laser_id);
    return {"/scan_" + k, "laser_" + k};
  }
  return {"/scan", "laser"};
}

// The laser's mounting, without the rounding noise (1e-16) that laser pose ⊖ robot pose leaves
// when a ROBOTLASER1 line gives the same pose twice.
Pose2 Mounting(const CarmenLaser& laser) {
  const Pose2& offset = laser.scan.laser_offset;
  constexpr double kNoise = 1e-12;
  if (std::abs(offset.x_m) < kNoise && std::abs(offset.y_m) < kNoise && std::abs(offset.theta_rad) < kNoise) {
    return Pose2();
  }
  return offset;
}

sensor_msgs::LaserScan ScanMessage(const CarmenLaser& laser, const ros::Time& stamp, const std::string& frame) {
  const LaserScan& scan = laser.scan;
  const std::size_t n = scan.size();
  sensor_msgs::LaserScan message;
  message.header.stamp = stamp;
  message.header.frame_id = frame;
  message.angle_min = static_cast<float>(scan.angle_min_rad);
  message.angle_increment = static_cast<float>(scan.angle_increment_rad);
  message.angle_max = static_cast<float>(scan.angle_min_rad + static_cast<double>(n - 1) * scan.angle_increment_rad);
  message.range_min = static_cast<float>(scan.range_min_m);
  const bool has_max = laser.type != LaserMessageType::kFlaser && laser.type != LaserMessageType::kRlaser &&
                       laser.recorded_max_range_m > 0.0;
  message.range_max = static_cast<float>(has_max ? laser.recorded_max_range_m : scan.range_max_m);
  message.ranges = scan.ranges_m;
  if (laser.remissions.size() == n) message.intensities = laser.remissions;
  return message;
}

// The ROBOTLASER1 and RAWLASER fields a LaserScan has no place for (a laser's constants), kept
// in the connection header: scans that differ in them go to connections of their own.
ros::M_string LaserConstants(const CarmenLaser& laser) {
  if (laser.type != LaserMessageType::kRobotLaser1 && laser.type != LaserMessageType::kRawLaser) return {};
  std::string fields;
  for (const double value :
       {static_cast<double>(laser.laser_type), laser.accuracy, static_cast<double>(laser.remission_mode),
        laser.forward_safety_dist, laser.side_safety_dist, laser.turn_axis}) {
    char text[32];
    const auto printed = std::to_chars(text, text + sizeof text, value);
    fields += (fields.empty() ? "" : " ") + std::string(text, printed.ptr);
  }
  return {{std::string(kCarmenLaserField), fields}};
}

std::string Payload(const CarmenContext& context) {
  const std::string line = FormatCarmenMessage(context);
  return line.substr(line.find(' ') + 1);
}

// Writes messages, each topic's connection under the publisher of its host.
class BagWriter {
 public:
  explicit BagWriter(rosbag::Bag& bag) : bag_(bag) {}

  // 'extra': more connection header fields, for what a ROS message has no field for.
  template <typename T>
  void Write(const std::string& topic, const ros::Time& time, const T& message, const std::string& host,
             bool latching = false, const ros::M_string& extra = {}) {
    auto& header = headers_[{topic, host, extra}];
    if (!header) {
      header = boost::make_shared<ros::M_string>();
      (*header)["type"] = ros::message_traits::datatype(message);
      (*header)["md5sum"] = ros::message_traits::md5sum(message);
      (*header)["message_definition"] = ros::message_traits::definition(message);
      (*header)["callerid"] = "/" + (host.empty() ? std::string("nohost") : host);
      if (latching) (*header)["latching"] = "1";
      header->insert(extra.begin(), extra.end());
    }
    bag_.write(topic, time, message, header);
  }

 private:
  rosbag::Bag& bag_;
  std::map<std::tuple<std::string, std::string, ros::M_string>, boost::shared_ptr<ros::M_string>> headers_;
};

void WriteMessages(rosbag::Bag& bag, const CarmenLog& log) {
  BagWriter writer(bag);
  // The mounting of each laser frame, from its first scan, as one latched /tf_static message.
  tf2_msgs::TFMessage mounts;
  std::map<std::string, bool> mounted;
  const CarmenLaser* first_laser = nullptr;
  for (const CarmenMessage& message : log.messages) {
    const auto* laser = std::get_if<CarmenLaser>(&message);
    if (laser == nullptr) continue;
    if (first_laser == nullptr) first_laser = laser;
    const LaserChannel channel = ChannelOf(*laser);
    if (mounted[channel.frame]) continue;
    mounted[channel.frame] = true;
    mounts.transforms.push_back(
        Transform(Mounting(*laser), RosTime(laser->stamp.timestamp_s, "scan"), kBaseFrame, channel.frame));
  }
  if (!log.messages.empty() && !mounts.transforms.empty()) {
    const MessageStamp& first =
        std::visit([](const auto& m) -> const MessageStamp& { return m.stamp; }, log.messages.front());
    writer.Write("/tf_static", RecordTime(first, "first message"), mounts, first_laser->stamp.host, true);
  }

  // header.seq numbers each topic's messages in the log's order, as a ROS publisher numbers them.
  std::map<std::string, std::uint32_t> seq;
  // The odometry poses written to /tf by stamp: a scan or ground truth whose odometry pose is
  // not among them gets its own /tf transform at its stamp, so that a reader finds it exactly.
  std::map<double, Pose2> tf_poses;
  const auto write_tf = [&](const Pose2& pose, const MessageStamp& when, const std::string& what) {
    const auto written = tf_poses.find(when.timestamp_s);
    if (written != tf_poses.end() && written->second.x_m == pose.x_m && written->second.y_m == pose.y_m &&
        written->second.theta_rad == pose.theta_rad) {
      return;
    }
    tf_poses[when.timestamp_s] = pose;
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(Transform(pose, RosTime(when.timestamp_s, what), kOdomFrame, kBaseFrame));
    tf.transforms.back().header.seq = seq["/tf"]++;
    writer.Write("/tf", RecordTime(when, what), tf, when.host);
  };
  for (const CarmenMessage& message : log.messages) {
    if (const auto* odometry = std::get_if<CarmenOdometry>(&message)) {
      const ros::Time stamp = RosTime(odometry->stamp.timestamp_s, "ODOM");
      const ros::Time recorded = RecordTime(odometry->stamp, "ODOM");
      nav_msgs::Odometry odom;
      odom.header.stamp = stamp;
      odom.header.seq = seq["/odom"]++;
      odom.header.frame_id = kOdomFrame;
      odom.child_frame_id = kBaseFrame;
      odom.pose.pose = PoseMessage(odometry->odometry.pose);
      odom.twist.twist.linear.x = odometry->odometry.tv_mps;
      odom.twist.twist.angular.z = odometry->odometry.rv_radps;
      writer.Write("/odom", recorded, odom, odometry->stamp.host);
      write_tf(odometry->odometry.pose, odometry->stamp, "ODOM");
    } else if (const auto* laser = std::get_if<CarmenLaser>(&message)) {
      const std::string name = MessageName(message);
      const LaserChannel channel = ChannelOf(*laser);
      write_tf(laser->robot_pose, laser->stamp, name);
      sensor_msgs::LaserScan scan = ScanMessage(*laser, RosTime(laser->stamp.timestamp_s, name), channel.frame);
      scan.header.seq = seq[channel.topic]++;
      writer.Write(channel.topic, RecordTime(laser->stamp, name), scan, laser->stamp.host, false,
                   LaserConstants(*laser));
    } else if (const auto* truth = std::get_if<CarmenTruePose>(&message)) {
      write_tf(truth->odom_pose, truth->stamp, "TRUEPOS");
      nav_msgs::Odometry odom;
      odom.header.stamp = RosTime(truth->stamp.timestamp_s, "TRUEPOS");
      odom.header.seq = seq["/ground_truth"]++;
      odom.header.frame_id = kWorldFrame;
      odom.child_frame_id = kBaseFrame;
      odom.pose.pose = PoseMessage(truth->true_pose);
      writer.Write("/ground_truth", RecordTime(truth->stamp, "TRUEPOS"), odom, truth->stamp.host);
    } else if (const auto* context = std::get_if<CarmenContext>(&message)) {
      std_msgs::String text;
      text.data = Payload(*context);
      writer.Write("/context", RecordTime(context->stamp, "CONTEXT"), text, context->stamp.host);
    }
  }
}

}  // namespace

Result<bool> WriteRosBag(const std::string& path, const CarmenLog& log) {
  const std::string temporary = path + ".partial-" + std::to_string(::getpid());
  try {
    rosbag::Bag bag;
    bag.open(temporary, rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    WriteMessages(bag, log);
    bag.close();
  } catch (const WriteError& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return InputError{path, 0, e.reason};
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return InputError{path, 0, std::string("cannot write the bag: ") + e.what()};
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return InputError{path, 0, "cannot write: " + ec.message()};
  }
  return true;
}

}  // namespace contextslam::frontend
