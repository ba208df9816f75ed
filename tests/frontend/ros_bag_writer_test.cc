// CARMEN logs written as ROS 1 bags and read back.
#include "frontend/ros_bag_writer.h"

#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/ros_bag_reader.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

// Every kind of record, microsecond stamps, a time 0, a heading near pi, two hosts; at equal
// stamps odometry first, then ground truth, scan, context (the order a bag's reader restores).
constexpr char kLog[] =
    "ODOM 0 0 0 0 0 0 0 robot 0\n"
    "TRUEPOS 0.5 -0.25 0.1 0 0 0 0 robot 0\n"
    "FLASER 4 1.5 2.25 81.83 3.125 0 0 0 0 0 0 0.000001 robot 0.000001\n"
    "ODOM 0.1 0.02 3.1415 0.5 -0.25 0 0.2 robot 0.2\n"
    "TRUEPOS 0.61 -0.2 3.1 0.1 0.02 3.1415 0.2 robot 0.2\n"
    "CONTEXT 2 BAKED%20GOODS 1.5 -0.25 2 TEA 0.5 0.5 1 0.2 camera 0.2\n"
    "ODOM 0.2 0.04 -3.1415 0.5 -0.25 0 0.4 robot 0.4\n"
    "ROBOTLASER1 0 -1.5 3.75 0.75 10 0 0 5 1 2 3 10 0.25 0 0.15 0.03 3.14159 0.15 0.03 3.14159 0.5 -0.25 0 0 0 "
    "0.3 robot 0.3\n"
    "CONTEXT 0 0.35 camera 0.35\n"
    "ROBOTLASER1 0 -1.5 3.75 0.75 10 0 0 5 4 5 6 7 8 0 0.2 0.04 -3.1415 0.2 0.04 -3.1415 0.5 -0.25 0 0 0 "
    "976052857.337284 robot 976052857.337284\n";

CarmenLog Parse(const std::string& text) {
  auto log = ParseCarmenLog(text, "test.clf", {});
  EXPECT_TRUE(log.ok()) << log.error().ToString();
  return log.value();
}

CarmenLog RoundTrip(const CarmenLog& log, const TempDir& dir) {
  const std::string path = dir.File("log.bag");
  const auto written = WriteRosBag(path, log);
  EXPECT_TRUE(written.ok()) << written.error().ToString();
  auto read = ReadRosBag(path, {}, {});
  EXPECT_TRUE(read.ok()) << read.error().ToString();
  return read.ok() ? read.value() : CarmenLog{};
}

TEST(RosBagWriterTest, EveryRecordComesBackExactly) {
  TempDir dir;
  // The last scan's stamp is far from the others; give it a log of its own below.
  std::string text = kLog;
  text.erase(text.rfind("ROBOTLASER1"));
  const CarmenLog log = Parse(text);
  const CarmenLog back = RoundTrip(log, dir);
  ASSERT_EQ(back.messages.size(), log.messages.size());
  for (std::size_t i = 0; i < log.messages.size(); ++i) {
    EXPECT_EQ(FormatCarmenMessage(back.messages[i]), FormatCarmenMessage(log.messages[i])) << "message " << i;
  }
}

TEST(RosBagWriterTest, ALargeStampComesBackExactly) {
  TempDir dir;
  const CarmenLog log = Parse(
      "ODOM 0.2 0.04 -3.1415 0.5 -0.25 0 976052857.3 nohost 976052857.3\n"
      "ROBOTLASER1 0 -1.5 3.75 0.75 10 0 0 5 4 5 6 7 8 0 0.2 0.04 -3.1415 0.2 0.04 -3.1415 0.5 -0.25 0 0 0 "
      "976052857.337284 nohost 976052857.337284\n");
  const CarmenLog back = RoundTrip(log, dir);
  ASSERT_EQ(back.messages.size(), 2u);
  EXPECT_EQ(FormatCarmenMessage(back.messages[1]), FormatCarmenMessage(log.messages[1]));
}

TEST(RosBagWriterTest, WritesTheTopicsRosToolsExpect) {
  TempDir dir;
  const std::string path = dir.File("log.bag");
  std::string text = kLog;
  text.erase(text.rfind("ROBOTLASER1"));
  ASSERT_TRUE(WriteRosBag(path, Parse(text)).ok());
  rosbag::Bag bag(path);
  std::map<std::string, std::string> types;
  std::map<std::string, std::size_t> counts;
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* c : view.getConnections()) types[c->topic] = c->datatype;
  for (const rosbag::MessageInstance& m : view) ++counts[m.getTopic()];
  EXPECT_EQ(types, (std::map<std::string, std::string>{{"/context", "std_msgs/String"},
                                                       {"/ground_truth", "nav_msgs/Odometry"},
                                                       {"/odom", "nav_msgs/Odometry"},
                                                       {"/scan", "sensor_msgs/LaserScan"},
                                                       {"/tf", "tf2_msgs/TFMessage"},
                                                       {"/tf_static", "tf2_msgs/TFMessage"}}));
  // /tf: the three ODOM, and the two scans stamped where no ODOM is.
  EXPECT_EQ(counts,
            (std::map<std::string, std::size_t>{
                {"/context", 2}, {"/ground_truth", 2}, {"/odom", 3}, {"/scan", 2}, {"/tf", 5}, {"/tf_static", 1}}));
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(std::string("/tf_static")))) {
    const auto tf = m.instantiate<tf2_msgs::TFMessage>();
    ASSERT_EQ(tf->transforms.size(), 1u);
    EXPECT_EQ(tf->transforms[0].header.frame_id, "base_link");
    EXPECT_EQ(tf->transforms[0].child_frame_id, "laser");
    EXPECT_TRUE(m.isLatching());
  }
}

TEST(RosBagWriterTest, KeepsTheMountingOfARobotLaser) {
  TempDir dir;
  // The laser 0.25 m ahead of the robot and turned by 0.5 rad.
  const CarmenLog log = Parse(
      "ODOM 1 2 0 0 0 0 1 nohost 1\n"
      "ROBOTLASER1 0 -1.5 3.75 0.75 10 0 0 5 1 2 3 4 5 0 1.25 2 0.5 1 2 0 0 0 0 0 0 1 nohost 1\n");
  const CarmenLog back = RoundTrip(log, dir);
  ASSERT_EQ(back.messages.size(), 2u);
  const auto& laser = std::get<CarmenLaser>(back.messages[1]);
  EXPECT_EQ(laser.type, LaserMessageType::kRobotLaser1);
  EXPECT_NEAR(laser.scan.laser_offset.x_m, 0.25, 1e-12);
  EXPECT_NEAR(laser.scan.laser_offset.theta_rad, 0.5, 1e-12);
  EXPECT_NEAR(laser.recorded_laser_pose.x_m, 1.25, 1e-12);
}

TEST(RosBagWriterTest, RejectsATimeARosStampCannotHold) {
  TempDir dir;
  const CarmenLog log = Parse("ODOM 0 0 0 0 0 0 -1.5 nohost -1.5\n");
  const auto written = WriteRosBag(dir.File("negative.bag"), log);
  ASSERT_FALSE(written.ok());
  EXPECT_THAT(written.error().ToString(), HasSubstr("ODOM at -1.5"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("negative.bag")));
}

}  // namespace
}  // namespace contextslam::frontend
