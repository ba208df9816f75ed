// ROS 1 bags written here with the rosbag library, read back as frames.
#include "frontend/ros_bag_reader.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "frontend/file_io.h"
#include "frontend/log_format.h"
#include "frontend/log_summary.h"
#include "frontend/sensor_frames.h"
#include "tests/frontend/test_bag.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::OdometryMessage;
using testing::ScanMessage;
using testing::TempDir;
using testing::TestBag;
using testing::Text;
using testing::Tf;
using testing::TransformMessage;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<SensorFrame> Frames(const std::string& path, const BagTopicOptions& topics = {},
                                const CarmenReadOptions& options = {}) {
  auto log = ReadRosBag(path, options, topics);
  EXPECT_TRUE(log.ok()) << log.error().ToString();
  if (!log.ok()) return {};
  return BuildSensorFrames(log.value());
}

std::string Error(const std::string& path, const BagTopicOptions& topics = {}, const CarmenReadOptions& options = {}) {
  auto log = ReadRosBag(path, options, topics);
  EXPECT_FALSE(log.ok());
  return log.ok() ? "" : log.error().ToString();
}

TEST(RosBagReaderTest, GivesAFramePerScanWithInterpolatedOdometryAndMounting) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  TestBag(path).WriteRobot();
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 1u);
  const SensorFrame& f = frames[0];
  EXPECT_EQ(f.timestamp_s, 1.5);
  // Halfway between (0, 0, 0) at 1 s and (1, 0, 0.2) at 2 s.
  EXPECT_NEAR(f.odometry.pose.x_m, 0.5, 1e-12);
  EXPECT_NEAR(f.odometry.pose.y_m, 0.0, 1e-12);
  EXPECT_NEAR(f.odometry.pose.theta_rad, 0.1, 1e-12);
  EXPECT_EQ(f.odometry.tv_mps, 0.5);
  EXPECT_NEAR(f.scan.laser_offset.x_m, 0.2, 1e-12);
  EXPECT_NEAR(f.scan.laser_offset.y_m, 0.1, 1e-12);
  EXPECT_NEAR(f.scan.laser_offset.theta_rad, 0.3, 1e-12);
  // The float32 angles and limits come back as the decimals they were written from.
  EXPECT_EQ(f.scan.angle_min_rad, -0.5);
  EXPECT_EQ(f.scan.angle_increment_rad, 0.25);
  EXPECT_EQ(f.scan.range_min_m, 0.1);
  EXPECT_EQ(f.scan.range_max_m, 10.0);
  EXPECT_EQ(f.scan.ranges_m, (std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f, 5.0f}));
}

TEST(RosBagReaderTest, MapsNanInfAndOutOfLimitRangesToInvalidAndNoReturnBeams) {
  TempDir dir;
  const std::string path = dir.File("ranges.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    bag.Write("/scan", 1.6, ScanMessage(1.6, {kNaN, kInf, -kInf, 0.05f, 12.0f, 10.0f, 9.99f}));
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 2u);
  const LaserScan& scan = frames[1].scan;
  ASSERT_EQ(scan.size(), 7u);
  // NaN, -inf and below range_min: invalid; +inf, beyond and at range_max: no-returns.
  const std::vector<bool> valid = {false, true, false, false, true, true, true};
  const std::vector<bool> no_return = {false, true, false, false, true, true, false};
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_EQ(scan.IsValid(i), valid[i]) << "beam " << i;
    EXPECT_EQ(scan.IsValid(i) && scan.IsNoReturn(i), no_return[i]) << "beam " << i;
    EXPECT_TRUE(std::isfinite(scan.ranges_m[i])) << "beam " << i;
  }
  EXPECT_EQ(scan.ranges_m[1], 10.0f);  // +inf becomes range_max
  EXPECT_EQ(scan.ranges_m[0], 0.0f);   // NaN becomes 0, below range_min
}

TEST(RosBagReaderTest, FollowsAChainOfStaticTransformsToTheLaser) {
  TempDir dir;
  const std::string path = dir.File("chain.bag");
  {
    TestBag bag(path);
    bag.Write("/tf_static", 1.0,
              Tf({TransformMessage(1.0, "base_link", "mount", 1.0, 0.0, M_PI / 2),
                  TransformMessage(1.0, "/mount", "/laser", 1.0, 0.0, 0.0)}));
    bag.Write("/odom", 1.0, OdometryMessage(1.0, 0.0, 0.0, 0.0));
    bag.Write("/scan", 1.0, ScanMessage(1.0, {1.0f, 1.0f, 1.0f}));
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 1u);
  // base -> mount: (1, 0), turned 90°; mount -> laser: 1 m ahead of the mount, i.e. +y.
  EXPECT_NEAR(frames[0].scan.laser_offset.x_m, 1.0, 1e-12);
  EXPECT_NEAR(frames[0].scan.laser_offset.y_m, 1.0, 1e-12);
  EXPECT_NEAR(frames[0].scan.laser_offset.theta_rad, M_PI / 2, 1e-12);
}

TEST(RosBagReaderTest, TakesTheMountingFromTfWithoutTfStatic) {
  TempDir dir;
  const std::string path = dir.File("tf-mount.bag");
  {
    TestBag bag(path);
    bag.Write("/tf", 1.0, Tf({TransformMessage(1.0, "base_link", "laser", -0.3, 0.0, M_PI)}));
    bag.Write("/odom", 1.0, OdometryMessage(1.0, 0.0, 0.0, 0.0));
    bag.Write("/scan", 1.0, ScanMessage(1.0, {1.0f, 1.0f, 1.0f}));
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].scan.laser_offset.x_m, -0.3, 1e-12);
  EXPECT_NEAR(std::abs(frames[0].scan.laser_offset.theta_rad), M_PI, 1e-12);
}

TEST(RosBagReaderTest, TakesOdometryFromTfWhenTheBagHasNoOdometryTopic) {
  TempDir dir;
  const std::string path = dir.File("tf-odom.bag");
  {
    TestBag bag(path);
    bag.Write("/tf", 1.0, Tf({TransformMessage(1.0, "odom", "base_footprint", 2.0, 0.0, 0.0)}));
    bag.Write("/scan", 1.25, ScanMessage(1.25, {1.0f, 1.0f, 1.0f}, "base_footprint"));
    bag.Write("/tf", 2.0, Tf({TransformMessage(2.0, "odom", "base_footprint", 2.0, 4.0, 0.4)}));
  }
  BagTopicOptions topics;
  topics.base_frame = "base_footprint";
  const auto frames = Frames(path, topics);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].odometry.pose.x_m, 2.0, 1e-12);
  EXPECT_NEAR(frames[0].odometry.pose.y_m, 1.0, 1e-12);
  EXPECT_NEAR(frames[0].odometry.pose.theta_rad, 0.1, 1e-12);
  // The scan is in the base frame itself: no mounting offset.
  EXPECT_EQ(frames[0].scan.laser_offset.x_m, 0.0);

  // With the default base frame the /tf transform is not the odometry.
  EXPECT_THAT(Error(path), AllOf(HasSubstr("no odometry"), HasSubstr("odom -> base_link")));
}

TEST(RosBagReaderTest, PutsMessagesInStampOrderWithinTheReorderWindow) {
  TempDir dir;
  const std::string path = dir.File("order.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    // Recorded late, stamped before the first scan.
    bag.Write("/scan", 3.0, ScanMessage(1.2, {7.0f, 7.0f, 7.0f}));
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].timestamp_s, 1.2);
  EXPECT_EQ(frames[0].scan.ranges_m[0], 7.0f);
  EXPECT_EQ(frames[1].timestamp_s, 1.5);

  CarmenReadOptions narrow;
  narrow.reorder_window_s = 0.5;
  EXPECT_THAT(Error(path, {}, narrow),
              AllOf(HasSubstr(path), HasSubstr("topic /scan"), HasSubstr("1.2 s"), HasSubstr("reorder window")));
}

TEST(RosBagReaderTest, ReadsContextPayloadsWithAndWithoutTheirStamp) {
  TempDir dir;
  const std::string path = dir.File("context.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    bag.Write("/context", 1.4, Text("2 EXIT 1.5 0.5 2 BAKED%20GOODS -1 2 1.5"));
    bag.Write("/context", 1.7, Text("1 TEA 3 0 1 1.45 robot 1.45"));  // stamped in the payload
    bag.Write("/scan", 1.8, ScanMessage(1.8, {1.0f, 1.0f, 1.0f}));
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(frames[0].context.size(), 3u);
  EXPECT_EQ(frames[0].context[0].text, "EXIT");
  EXPECT_EQ(frames[0].context[0].timestamp_s, 1.4);
  EXPECT_EQ(frames[0].context[0].position_m, Eigen::Vector3d(1.5, 0.5, 2.0));
  EXPECT_EQ(frames[0].context[1].text, "BAKED GOODS");
  EXPECT_EQ(frames[0].context[2].text, "TEA");
  EXPECT_EQ(frames[0].context[2].timestamp_s, 1.45);
  EXPECT_TRUE(frames[1].context.empty());
}

TEST(RosBagReaderTest, RejectsAContextStringThatIsNotAPayload) {
  TempDir dir;
  const std::string path = dir.File("bad-context.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    bag.Write("/context", 1.25, Text("2 EXIT 1.5 0.5 2"));
  }
  EXPECT_THAT(Error(path), AllOf(HasSubstr("topic /context"), HasSubstr("1.25 s"), HasSubstr("not a CONTEXT payload")));
}

TEST(RosBagReaderTest, AsksForAScanTopicWhenThereAreSeveral) {
  TempDir dir;
  const std::string path = dir.File("two-lasers.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    bag.Write("/rear_scan", 1.5, ScanMessage(1.5, {1.0f, 1.0f, 1.0f}));
  }
  EXPECT_THAT(Error(path), AllOf(HasSubstr("several sensor_msgs/LaserScan topics"), HasSubstr("/rear_scan, /scan"),
                                 HasSubstr("--scan-topic")));
  BagTopicOptions topics;
  topics.scan_topic = "/rear_scan";
  const auto frames = Frames(path, topics);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].scan.size(), 3u);
}

TEST(RosBagReaderTest, NamesAMissingTopicAndTheTopicsThereAre) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  TestBag(path).WriteRobot();
  BagTopicOptions topics;
  topics.scan_topic = "/base_scan";
  EXPECT_THAT(Error(path, topics), AllOf(HasSubstr(path), HasSubstr("no topic /base_scan"), HasSubstr("--scan-topic"),
                                         HasSubstr("sensor_msgs/LaserScan topics: /scan")));
  topics = {};
  topics.odom_topic = "/wheel_odom";
  EXPECT_THAT(Error(path, topics), HasSubstr("no topic /wheel_odom (--odom-topic); nav_msgs/Odometry topics: /odom"));
}

TEST(RosBagReaderTest, RejectsATopicOfTheWrongType) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  TestBag(path).WriteRobot();
  BagTopicOptions topics;
  topics.odom_topic = "/scan";
  EXPECT_THAT(Error(path, topics), HasSubstr("topic /scan holds sensor_msgs/LaserScan, not nav_msgs/Odometry"));

  // A message of another type on the topic: rosbag files it under the topic's connection, whose
  // type it does not have, so its bytes do not read as one.
  const std::string mixed = dir.File("mixed.bag");
  {
    TestBag bag(mixed);
    bag.WriteRobot();
    bag.Write("/odom", 2.5, Text("not odometry"));
  }
  EXPECT_THAT(Error(mixed), AllOf(HasSubstr(mixed), HasSubstr("topic /odom, message at 2.5 s: cannot be read")));
}

TEST(RosBagReaderTest, NamesAMissingTransformWithTheScanAndItsTime) {
  TempDir dir;
  const std::string path = dir.File("no-mount.bag");
  {
    TestBag bag(path);
    bag.Write("/odom", 1.0, OdometryMessage(1.0, 0.0, 0.0, 0.0));
    bag.Write("/scan", 1.5, ScanMessage(1.5, {1.0f, 1.0f, 1.0f}, "hokuyo"));
  }
  EXPECT_THAT(Error(path), AllOf(HasSubstr(path), HasSubstr("topic /scan, message at 1.5 s"),
                                 HasSubstr("no transform from base_link to the scan's frame hokuyo")));
}

TEST(RosBagReaderTest, FailsCleanlyOnATruncatedBag) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  {
    TestBag bag(path, rosbag::compression::LZ4);
    for (int i = 0; i < 200; ++i) {
      bag.Write("/odom", 1.0 + 0.1 * i, OdometryMessage(1.0 + 0.1 * i, 0.01 * i, 0.0, 0.0));
      bag.Write("/scan", 1.05 + 0.1 * i, ScanMessage(1.05 + 0.1 * i, std::vector<float>(360, 2.0f), "base_link"));
    }
  }
  ASSERT_TRUE(ReadRosBag(path, {}, {}).ok());
  const std::string content = ReadWholeFile(path).value();
  for (const double fraction : {0.9, 0.5, 0.1}) {
    const std::string cut =
        dir.Write("cut.bag", content.substr(0, static_cast<std::size_t>(fraction * content.size())));
    EXPECT_THAT(Error(cut), HasSubstr(cut)) << fraction;
  }
  // Only the 13-byte magic line: a bag without even its header.
  EXPECT_THAT(Error(dir.Write("magic.bag", "#ROSBAG V2.0\n")), HasSubstr("magic.bag"));
}

TEST(RosBagReaderTest, FailsCleanlyOnCorruptBytes) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  {
    TestBag bag(path, rosbag::compression::LZ4);
    for (int i = 0; i < 100; ++i) {
      bag.Write("/odom", 1.0 + 0.1 * i, OdometryMessage(1.0 + 0.1 * i, 0.01 * i, 0.0, 0.0));
      bag.Write("/scan", 1.05 + 0.1 * i, ScanMessage(1.05 + 0.1 * i, std::vector<float>(360, 2.0f), "base_link"));
    }
  }
  std::string content = ReadWholeFile(path).value();
  // Garbage over the middle of the file: inside the compressed chunk data.
  for (std::size_t i = content.size() / 3; i < content.size() / 3 + 64; ++i) content[i] = static_cast<char>(0xA5);
  const std::string corrupt = dir.Write("corrupt.bag", content);
  EXPECT_THAT(Error(corrupt), AllOf(HasSubstr(corrupt), HasSubstr("cannot")));
}

TEST(RosBagReaderTest, FailsCleanlyOnACorruptIndexThatSendsTheLibraryOutsideItsBuffers) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  {
    TestBag bag(path, rosbag::compression::BZ2);
    for (int i = 0; i < 300; ++i) {
      bag.Write("/odom", 1.0 + 0.1 * i, OdometryMessage(1.0 + 0.1 * i, 0.01 * i, 0.0, 0.0));
      bag.Write("/scan", 1.05 + 0.1 * i, ScanMessage(1.05 + 0.1 * i, std::vector<float>(360, 2.0f), "base_link"));
    }
  }
  const std::string content = ReadWholeFile(path).value();
  // The index records after each chunk ("op" 4) give each message's offset in the chunk: garbage
  // there makes rosbag read wherever it points.
  const std::string index_op = std::string("op=") + '\x04';
  std::size_t corrupted = 0;
  for (std::size_t at = content.find(index_op); at != std::string::npos; at = content.find(index_op, at + 1)) {
    std::string bad = content;
    for (std::size_t i = at + 40; i < std::min(bad.size(), at + 200); ++i) bad[i] = static_cast<char>(0x7F ^ i);
    const std::string file = dir.Write("bad-index.bag", bad);
    EXPECT_THAT(Error(file), AllOf(HasSubstr(file), HasSubstr("the bag is corrupt: reading its messages failed")));
    (void)SummarizeRosBag(file);  // returns, whatever it finds
    ++corrupted;
  }
  EXPECT_GT(corrupted, 0u);
}

TEST(RosBagReaderTest, ExplainsAnUnindexedBag) {
  TempDir dir;
  const std::string path = dir.File("robot.bag");
  TestBag(path).WriteRobot();
  std::string content = ReadWholeFile(path).value();
  // An interrupted recording never writes its index: the header's index_pos stays 0.
  const std::size_t field = content.find("index_pos=");
  ASSERT_NE(field, std::string::npos);
  std::memset(&content[field + std::strlen("index_pos=")], 0, 8);
  const std::string unindexed = dir.Write("unindexed.bag", content);
  EXPECT_THAT(Error(unindexed), AllOf(HasSubstr(unindexed), HasSubstr("not indexed"), HasSubstr("rosbag reindex")));
}

TEST(RosBagReaderTest, FailsOnABagWithoutScans) {
  TempDir dir;
  const std::string path = dir.File("odom-only.bag");
  TestBag(path).Write("/odom", 1.0, OdometryMessage(1.0, 0.0, 0.0, 0.0));
  EXPECT_THAT(Error(path), HasSubstr("holds no sensor_msgs/LaserScan topic"));
}

TEST(RosBagReaderTest, ReadsALargeBagInSlicesWithoutLosingOrRepeatingAMessage) {
  TempDir dir;
  const std::string path = dir.File("large.bag");
  constexpr int kScans = 6000;  // with as many odometry readings: read in slices
  {
    TestBag bag(path, rosbag::compression::LZ4);
    bag.Write("/tf_static", 1.0, Tf({TransformMessage(1.0, "base_link", "laser", 0.0, 0.0, 0.0)}));
    for (int i = 0; i < kScans; ++i) {
      const double t = 1.0 + 0.1 * i;
      bag.Write("/odom", t, OdometryMessage(t, 0.5 * i, 0.0, 0.0));
      bag.Write("/scan", t + 0.05, ScanMessage(t + 0.05, {static_cast<float>(i), 1.0f, 1.0f}));
    }
  }
  const auto frames = Frames(path);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kScans));
  for (int i = 0; i < kScans; ++i) {
    ASSERT_EQ(frames[i].scan.ranges_m[0], static_cast<float>(i)) << i;
    // Halfway between readings i and i + 1 (held after the last).
    ASSERT_NEAR(frames[i].odometry.pose.x_m, i + 1 < kScans ? 0.5 * i + 0.25 : 0.5 * i, 1e-9) << i;
  }
}

TEST(LogFormatTest, TellsABagFromACarmenLogByContentNotName) {
  TempDir dir;
  const std::string bag = dir.File("looks-like.clf");
  TestBag(bag).WriteRobot();
  ASSERT_TRUE(DetectLogFormat(bag).ok());
  EXPECT_EQ(DetectLogFormat(bag).value(), LogFormat::kRosBag);
  const auto read = ReadLog(bag, {}, {});
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read.value().report.message_counts.at("ROBOTLASER1"), 1u);

  const std::string carmen = dir.Write("looks-like.bag", "ODOM 0 0 0 0 0 0 1 host 1\n");
  EXPECT_EQ(DetectLogFormat(carmen).value(), LogFormat::kCarmen);
  EXPECT_THAT(DetectLogFormat(dir.Write("ros2.bag", "#ROSBAG V3.0\n")).error().ToString(),
              HasSubstr("only version 2.0"));
  EXPECT_THAT(DetectLogFormat(dir.File("missing.bag")).error().ToString(), HasSubstr("cannot open"));
}

// The CARMEN reader's odometry bound holds for bags too: a pose 1000 km off is an error naming
// the file and the message's time, or, lenient, a listed skip.
TEST(RosBagReaderTest, AnOdometryJumpIsAnErrorOrASkip) {
  TempDir dir;
  const std::string path = dir.File("jump.bag");
  {
    TestBag bag(path);
    bag.WriteRobot();
    bag.Write("/odom", 2.5, OdometryMessage(2.5, 1e6, 0.0, 0.2, 0.5));
    bag.Write("/odom", 3.0, OdometryMessage(3.0, 1.5, 0.0, 0.2, 0.5));
  }
  const auto strict = ReadLog(path, {}, {});
  ASSERT_FALSE(strict.ok());
  EXPECT_THAT(strict.error().ToString(), AllOf(HasSubstr(path), HasSubstr("ODOM odometry pose at 2.500000 s jumps"),
                                               HasSubstr("max_odometry_jump_m")));
  CarmenReadOptions lenient;
  lenient.skip_bad_lines = true;
  const auto skipped = ReadLog(path, lenient, {});
  ASSERT_TRUE(skipped.ok()) << skipped.error().ToString();
  EXPECT_EQ(skipped.value().report.bad_lines.size(), 1u);
  for (const CarmenMessage& m : skipped.value().messages) {
    if (const auto* o = std::get_if<CarmenOdometry>(&m)) {
      EXPECT_LT(o->odometry.pose.x_m, 10.0);
    }
  }
}

}  // namespace
}  // namespace contextslam::frontend
