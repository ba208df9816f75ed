#pragma once

// Small ROS 1 bags for tests, written with the rosbag library the reader uses.
#include <cmath>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

namespace contextslam::testing {

inline ros::Time RosTime(double seconds) { return ros::Time(seconds); }

inline geometry_msgs::Quaternion Yaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

inline nav_msgs::Odometry OdometryMessage(double t, double x, double y, double yaw, double tv = 0.0) {
  nav_msgs::Odometry odom;
  odom.header.stamp = RosTime(t);
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position.x = x;
  odom.pose.pose.position.y = y;
  odom.pose.pose.orientation = Yaw(yaw);
  odom.twist.twist.linear.x = tv;
  return odom;
}

inline geometry_msgs::TransformStamped TransformMessage(double t, const std::string& parent, const std::string& child,
                                                        double x, double y, double yaw) {
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = RosTime(t);
  transform.header.frame_id = parent;
  transform.child_frame_id = child;
  transform.transform.translation.x = x;
  transform.transform.translation.y = y;
  transform.transform.rotation = Yaw(yaw);
  return transform;
}

inline tf2_msgs::TFMessage Tf(std::vector<geometry_msgs::TransformStamped> transforms) {
  tf2_msgs::TFMessage tf;
  tf.transforms = std::move(transforms);
  return tf;
}

// Five beams from -0.5 rad by 0.25 rad, limits 0.1 and 10 m.
inline sensor_msgs::LaserScan ScanMessage(double t, std::vector<float> ranges, const std::string& frame = "laser") {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = RosTime(t);
  scan.header.frame_id = frame;
  scan.angle_min = -0.5f;
  scan.angle_increment = 0.25f;
  scan.angle_max = scan.angle_min + scan.angle_increment * static_cast<float>(ranges.size() - 1);
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.ranges = std::move(ranges);
  return scan;
}

inline std_msgs::String Text(const std::string& text) {
  std_msgs::String message;
  message.data = text;
  return message;
}

// A bag open for writing at 'path'; closed (and indexed) when it goes out of scope or Close().
class TestBag {
 public:
  explicit TestBag(const std::string& path, rosbag::CompressionType compression = rosbag::compression::Uncompressed) {
    bag_.open(path, rosbag::bagmode::Write);
    bag_.setCompression(compression);
  }
  template <typename T>
  TestBag& Write(const std::string& topic, double record_time_s, const T& message) {
    bag_.write(topic, RosTime(record_time_s), message);
    return *this;
  }
  // The usual robot: /odom at 1 and 2 s, /tf_static base_link -> laser (0.2, 0.1, 0.3 rad), a
  // scan at 1.5 s.
  TestBag& WriteRobot() {
    Write("/tf_static", 1.0, Tf({TransformMessage(1.0, "base_link", "laser", 0.2, 0.1, 0.3)}));
    Write("/odom", 1.0, OdometryMessage(1.0, 0.0, 0.0, 0.0, 0.5));
    Write("/scan", 1.5, ScanMessage(1.5, {1.0f, 2.0f, 3.0f, 4.0f, 5.0f}));
    Write("/odom", 2.0, OdometryMessage(2.0, 1.0, 0.0, 0.2, 0.5));
    return *this;
  }
  void Close() { bag_.close(); }

 private:
  rosbag::Bag bag_;
};

}  // namespace contextslam::testing
