#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "frontend/context_observation.h"
#include "frontend/laser_scan.h"
#include "frontend/odometry.h"
#include "frontend/pose2.h"

namespace contextslam::frontend {

// The in-memory form of a CARMEN log: the messages that contextslam uses, each with the fields a
// writer needs to reproduce its line. Line layouts are in DESIGN.md and
// ../shared/data/carmen/README.md; CONTEXT is contextslam's own extension.

// The three fields that end every timed CARMEN line.
struct MessageStamp {
  double timestamp_s = 0.0;         // ipc_timestamp: the time the data was taken
  std::string host = "nohost";      // ipc_hostname
  double logger_timestamp_s = 0.0;  // when the logger wrote it
};

enum class LaserMessageType {
  kFlaser,       // FLASER: front laser, no beam angles (beam i at -90° + i·180°/N)
  kRlaser,       // RLASER: rear laser, same layout, pointing backwards
  kRobotLaser1,  // ROBOTLASER1: angles, limits, laser pose and robot pose
  kRawLaser,     // RAWLASER1..4: angles and limits, no pose (taken from ODOM by timestamp)
};

struct CarmenLaser {
  LaserMessageType type = LaserMessageType::kFlaser;
  int raw_laser_id = 1;  // the k of RAWLASERk
  MessageStamp stamp;
  // Angles, range limits and the laser's offset on the robot; scan.timestamp_s == stamp.timestamp_s.
  LaserScan scan;
  // Robot pose in the odometry frame at the scan's time. For FLASER/RLASER the odom_* fields,
  // for ROBOTLASER1 robot_pose, for RAWLASER interpolated from the ODOM stream.
  Pose2 robot_pose;
  // The laser pose as recorded (FLASER x y theta, ROBOTLASER1 laser_pose); unused by RAWLASER.
  Pose2 recorded_laser_pose;
  // Fields of ROBOTLASER1/RAWLASER kept only to write the line back.
  int laser_type = 0;
  double recorded_max_range_m = 0.0;
  double accuracy = 0.0;
  int remission_mode = 0;
  std::vector<float> remissions;
  double laser_tv = 0.0, laser_rv = 0.0;
  double forward_safety_dist = 0.0, side_safety_dist = 0.0, turn_axis = 0.0;
};

struct CarmenOdometry {
  MessageStamp stamp;
  Odometry odometry;  // odometry.timestamp_s == stamp.timestamp_s
  double accel = 0.0;
};

// TRUEPOS: the ground-truth pose (simulators) and the odometry pose at that time.
struct CarmenTruePose {
  MessageStamp stamp;
  Pose2 true_pose;
  Pose2 odom_pose;
};

struct CarmenContext {
  MessageStamp stamp;
  std::vector<ContextObservation> observations;  // each with timestamp_s == stamp.timestamp_s
};

// PARAM name value [...]: configuration, not time-ordered data. What follows the value is
// usually a stamp, but real logs also hold values with spaces and stamps without a time, so it
// is kept verbatim.
struct CarmenParam {
  std::string name;
  std::string value;
  std::string trailing;  // the fields after the value, separated by single spaces
};

using CarmenMessage = std::variant<CarmenOdometry, CarmenLaser, CarmenTruePose, CarmenContext>;

// The timestamp of any timed message.
double MessageTime(const CarmenMessage& message);
// The message name as it starts its line ("ODOM", "FLASER", "RAWLASER2", ...).
std::string MessageName(const CarmenMessage& message);

struct BadLine {
  std::size_t line = 0;
  std::string reason;
};

// What reading a log found, for report.json.
struct CarmenReadReport {
  std::size_t lines = 0;
  std::size_t comment_lines = 0;
  std::size_t blank_lines = 0;
  std::map<std::string, std::size_t> message_counts;  // messages used, by name
  std::map<std::string, std::size_t> skipped_types;   // well-formed but unused, by name
  std::vector<BadLine> bad_lines;                     // only with skip_bad_lines
  // Per message stream: how often a message is stamped earlier than the previous one of its
  // name, and the largest such step.
  std::map<std::string, std::size_t> backward_jumps;
  std::map<std::string, double> max_backward_jump_s;
  // Messages that time ordering moved away from their place in the file.
  std::size_t reordered_messages = 0;
};

struct CarmenLog {
  std::vector<CarmenMessage> messages;  // in time order unless read with file_order
  std::vector<CarmenParam> params;      // in file order
  CarmenReadReport report;
};

}  // namespace contextslam::frontend
