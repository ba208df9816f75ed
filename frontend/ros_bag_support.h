#pragma once

// What the ROS bag reader's parts share (frontend/ros_bag_*.cc): the message types and topics
// it knows, its error, and small conversions. Not for use outside the bag reader.

#include <charconv>
#include <sstream>
#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>

#include "frontend/pose2.h"
#include "frontend/ros_conversions.h"

namespace contextslam::frontend::ros_bag {

inline constexpr char kLaserScanType[] = "sensor_msgs/LaserScan";
inline constexpr char kOdometryType[] = "nav_msgs/Odometry";
inline constexpr char kStringType[] = "std_msgs/String";
inline constexpr char kTfType[] = "tf2_msgs/TFMessage";
inline constexpr char kTfTopic[] = "/tf";
inline constexpr char kTfStaticTopic[] = "/tf_static";
inline constexpr char kDefaultContextTopic[] = "/context";

// A failure inside the reader, carried to ReadRosBag's boundary.
struct BagError {
  std::string reason;
};

inline std::string Number(double value) {
  char text[32];
  const auto printed = std::to_chars(text, text + sizeof text, value);
  return std::string(text, printed.ptr);
}

inline std::string SecondsToTheMillisecond(double seconds) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << seconds;
  return out.str();
}

// "topic /scan, message at 12.5 s: " for errors about one message.
inline std::string At(const std::string& topic, double time_s) {
  return "topic " + topic + ", message at " + Number(time_s) + " s: ";
}

inline std::string Frame(std::string frame) {
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  return frame;
}

inline double Seconds(const ros::Time& time) { return SecondsFromStamp(time.sec, time.nsec); }

inline Pose2 PoseOf(const geometry_msgs::Pose& pose) {
  const auto& q = pose.orientation;
  return {pose.position.x, pose.position.y, YawFromQuaternion(q.x, q.y, q.z, q.w)};
}

inline Pose2 PoseOf(const geometry_msgs::Transform& transform) {
  const auto& q = transform.rotation;
  return {transform.translation.x, transform.translation.y, YawFromQuaternion(q.x, q.y, q.z, q.w)};
}

inline std::string Join(const std::vector<std::string>& items) {
  std::string joined;
  for (const auto& item : items) joined += (joined.empty() ? "" : ", ") + item;
  return joined;
}

}  // namespace contextslam::frontend::ros_bag
