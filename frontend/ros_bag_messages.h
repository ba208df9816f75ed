#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <rosbag/message_instance.h>
#include <sensor_msgs/LaserScan.h>

#include "frontend/carmen_log.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/ros_bag_support.h"

namespace contextslam::frontend::ros_bag {

// Where a message came from in the bag, for the CARMEN stamp fields.
MessageStamp StampOf(const rosbag::MessageInstance& m, double header_time_s);

// The planar transforms of /tf_static and /tf other than the odometry: the laser's mounting.
class MountingTree {
 public:
  // The first transform seen for each child frame; /tf_static wins over /tf.
  void Add(const geometry_msgs::TransformStamped& t, bool is_static) {
    const std::string child = Frame(t.child_frame_id);
    auto found = parents_.find(child);
    if (found != parents_.end() && (found->second.is_static || !is_static)) return;
    parents_[child] = {Frame(t.header.frame_id), PoseOf(t.transform), is_static};
  }

  // The pose of 'frame' in 'base', through the chain of parents; nothing when they do not meet.
  std::optional<Pose2> Find(const std::string& base, const std::string& frame) const {
    Pose2 pose;  // frame in 'current'
    std::string current = frame;
    for (std::size_t depth = 0; depth <= parents_.size(); ++depth) {
      if (current == base) return pose;
      const auto parent = parents_.find(current);
      if (parent == parents_.end()) return std::nullopt;
      pose = parent->second.pose.Compose(pose);
      current = parent->second.frame;
    }
    return std::nullopt;  // a cycle
  }

 private:
  struct Parent {
    std::string frame;
    Pose2 pose;
    bool is_static = false;
  };
  std::map<std::string, Parent> parents_;
};

// A LaserScan as a CARMEN laser message: FLASER when its beams lie as a FLASER's do
// (-90° + i·180°/N), else ROBOTLASER1; NaN, -inf and readings below range_min are invalid (0),
// +inf a no-return at range_max.
CarmenLaser LaserOf(const sensor_msgs::LaserScan& scan, const MessageStamp& stamp, const CarmenReadOptions& options);

// A ROBOTLASER1's constants, when the bag was written from one (see kCarmenLaserField).
void ReadLaserConstants(const rosbag::MessageInstance& m, CarmenLaser& laser);

// The CONTEXT message a /context string holds: "n text_1 x_1 y_1 z_1 ... [timestamp host
// logger_timestamp]"; without the stamp, the message's record time stands for it. Throws
// BagError naming 'topic' for a string that is not one.
CarmenContext ContextOf(const std::string& payload, const rosbag::MessageInstance& m, const std::string& topic);

}  // namespace contextslam::frontend::ros_bag
