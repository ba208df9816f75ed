#include "frontend/carmen_log_writer.h"

#include <gtest/gtest.h>

#include "frontend/carmen_log_reader.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

// A log with every message type contextslam writes, with values that do not print short.
CarmenLog SampleLog() {
  CarmenLog log;
  log.params.push_back({"robot_front_laser_max", "81.9", ""});
  log.params.push_back({"laser_type", "sick", "0.5 pippo 0.51"});

  CarmenOdometry odom;
  odom.stamp = {1.123456, "nohost", 1.1234567};
  odom.odometry = {1.123456, Pose2(0.1, -2.0 / 3.0, 1.0 / 7.0), 0.31, -0.02};
  log.messages.push_back(odom);

  CarmenLaser flaser;
  flaser.stamp = {1.2, "nohost", 1.2};
  flaser.scan.timestamp_s = 1.2;
  flaser.scan.ranges_m = {1.07f, 0.3333333f, 81.83f};
  flaser.scan.angle_min_rad = -M_PI / 2.0;
  flaser.scan.angle_increment_rad = M_PI / 3.0;
  flaser.scan.range_max_m = 40.0;
  flaser.robot_pose = Pose2(0.2, 0.1, 0.3);
  flaser.recorded_laser_pose = Pose2(0.25, 0.1, 0.3);
  log.messages.push_back(flaser);

  CarmenLaser robot_laser;
  robot_laser.type = LaserMessageType::kRobotLaser1;
  robot_laser.stamp = {1.3, "sim", 1.31};
  robot_laser.scan.timestamp_s = 1.3;
  robot_laser.scan.ranges_m = {2.5f, 11.0f};
  robot_laser.scan.angle_min_rad = -2.356194490192345;
  robot_laser.scan.angle_increment_rad = 0.017453292519943295;
  robot_laser.recorded_max_range_m = 10.0;
  robot_laser.scan.range_max_m = 10.0;
  robot_laser.robot_pose = Pose2(1.0, 2.0, 0.5);
  robot_laser.recorded_laser_pose = robot_laser.robot_pose.Compose(Pose2(0.2, 0.0, 0.0));
  robot_laser.scan.laser_offset = robot_laser.robot_pose.Between(robot_laser.recorded_laser_pose);
  robot_laser.remissions = {0.5f, 0.25f};
  robot_laser.turn_axis = 1e5;
  log.messages.push_back(robot_laser);

  CarmenTruePose truth;
  truth.stamp = {1.4, "sim", 1.4};
  truth.true_pose = Pose2(1.1, 2.1, -3.1);
  truth.odom_pose = Pose2(1.0, 2.0, 3.1);
  log.messages.push_back(truth);

  CarmenContext context;
  context.stamp = {1.5, "sim", 1.5};
  context.observations.push_back({1.5, "PASTA & RICE 100%", Eigen::Vector3d(1.25, -0.5, 2.7)});
  context.observations.push_back({1.5, "TEA", Eigen::Vector3d(0.1, 0.2, 0.3)});
  log.messages.push_back(context);
  return log;
}

void ExpectSameLog(const CarmenLog& expected, const CarmenLog& actual) {
  ASSERT_EQ(expected.params.size(), actual.params.size());
  for (std::size_t i = 0; i < expected.params.size(); ++i) {
    EXPECT_EQ(expected.params[i].name, actual.params[i].name);
    EXPECT_EQ(expected.params[i].value, actual.params[i].value);
    EXPECT_EQ(expected.params[i].trailing, actual.params[i].trailing);
  }
  ASSERT_EQ(expected.messages.size(), actual.messages.size());
  // Formatting is the most complete comparison there is: every field appears in the line.
  for (std::size_t i = 0; i < expected.messages.size(); ++i) {
    EXPECT_EQ(FormatCarmenMessage(expected.messages[i]), FormatCarmenMessage(actual.messages[i]));
  }
}

TEST(CarmenLogWriterTest, WriteThenReadGivesBackTheSameData) {
  const CarmenLog log = SampleLog();
  auto read = ParseCarmenLog(FormatCarmenLog(log), "round.log", {});
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  ExpectSameLog(log, read.value());

  // Field by field for what formatting could hide (derived values the reader recomputes).
  const auto& odom = std::get<CarmenOdometry>(read.value().messages[0]);
  EXPECT_EQ(odom.odometry.pose.y_m, -2.0 / 3.0);
  EXPECT_EQ(odom.stamp.logger_timestamp_s, 1.1234567);
  const auto& flaser = std::get<CarmenLaser>(read.value().messages[1]);
  EXPECT_EQ(flaser.scan.ranges_m, (std::vector<float>{1.07f, 0.3333333f, 81.83f}));
  EXPECT_TRUE(flaser.scan.IsNoReturn(2));
  const auto& robot_laser = std::get<CarmenLaser>(read.value().messages[2]);
  EXPECT_NEAR(robot_laser.scan.laser_offset.x_m, 0.2, 1e-12);
  EXPECT_EQ(robot_laser.scan.angle_increment_rad, 0.017453292519943295);
  EXPECT_TRUE(robot_laser.scan.IsNoReturn(1));
  const auto& context = std::get<CarmenContext>(read.value().messages[4]);
  EXPECT_EQ(context.observations[0].text, "PASTA & RICE 100%");
  EXPECT_EQ(context.observations[0].position_m, Eigen::Vector3d(1.25, -0.5, 2.7));
}

TEST(CarmenLogWriterTest, GzipFileRoundTrips) {
  testing::TempDir dir;
  const CarmenLog log = SampleLog();
  const std::string path = dir.File("sample.clf.gz");
  ASSERT_TRUE(WriteCarmenLog(path, log).ok());
  // It really is compressed: gzip's magic bytes.
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {};
  in.read(magic, 2);
  EXPECT_EQ(static_cast<unsigned char>(magic[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(magic[1]), 0x8b);
  auto read = ReadCarmenLog(path, {});
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  ExpectSameLog(log, read.value());
}

}  // namespace
}  // namespace contextslam::frontend
