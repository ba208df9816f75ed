// End-to-end: `contextslam convert` and `contextslam info`, and mapping a bag, as a user runs them.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/file_io.h"
#include "frontend/ros_conversions.h"
#include "frontend/trajectory_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunContextslam;
using testing::RunResult;
using testing::TempDir;

const std::string kWorld = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml";
const std::string kIntelExcerpt = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/intel-excerpt.clf.gz";

frontend::CarmenLog ReadLog(const std::string& path) {
  auto log = frontend::ReadCarmenLog(path, {});
  EXPECT_TRUE(log.ok()) << log.error().ToString();
  return log.ok() ? log.value() : frontend::CarmenLog{};
}

bool SameStampToTheNanosecond(double a, double b) {
  const frontend::RosStamp sa = frontend::StampFromSeconds(a), sb = frontend::StampFromSeconds(b);
  return sa.sec == sb.sec && sa.nsec == sb.nsec;
}

// Every record of 'back' equals that of 'original', field for field; times to the nanosecond
// (a ROS time's resolution) when 'exact_times' is false.
void ExpectSameRecords(const frontend::CarmenLog& original, const frontend::CarmenLog& back, bool exact_times) {
  ASSERT_EQ(back.messages.size(), original.messages.size());
  for (std::size_t i = 0; i < original.messages.size(); ++i) {
    frontend::CarmenMessage copy = back.messages[i];
    const frontend::MessageStamp& want = std::visit([](const auto& m) { return m.stamp; }, original.messages[i]);
    std::visit(
        [&](auto& m) {
          ASSERT_TRUE(SameStampToTheNanosecond(m.stamp.timestamp_s, want.timestamp_s)) << "message " << i;
          ASSERT_TRUE(SameStampToTheNanosecond(m.stamp.logger_timestamp_s, want.logger_timestamp_s)) << "message " << i;
          if (exact_times) return;
          m.stamp.timestamp_s = want.timestamp_s;
          m.stamp.logger_timestamp_s = want.logger_timestamp_s;
          if constexpr (std::is_same_v<std::decay_t<decltype(m)>, frontend::CarmenContext>) {
            for (auto& o : m.observations) o.timestamp_s = want.timestamp_s;
          }
        },
        copy);
    ASSERT_EQ(frontend::FormatCarmenMessage(copy), frontend::FormatCarmenMessage(original.messages[i]))
        << "message " << i;
  }
}

TEST(ConvertCommandTest, ASimulatedRunComesBackFromItsBagRecordForRecord) {
  TempDir dir;
  const std::string log = dir.File("run.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 40 --seed 2").exit_code, 0);
  const RunResult to_bag = RunContextslam("convert " + log + " -o " + dir.File("run.bag"));
  ASSERT_EQ(to_bag.exit_code, 0) << to_bag.output;
  EXPECT_THAT(to_bag.output, HasSubstr("ROBOTLASER1"));
  const RunResult back = RunContextslam("convert " + dir.File("run.bag") + " -o " + dir.File("back.clf.gz"));
  ASSERT_EQ(back.exit_code, 0) << back.output;

  const frontend::CarmenLog original = ReadLog(log);
  const frontend::CarmenLog returned = ReadLog(dir.File("back.clf.gz"));
  for (const char* name : {"ODOM", "ROBOTLASER1", "TRUEPOS", "CONTEXT"}) {
    ASSERT_GT(original.report.message_counts.at(name), 0u) << name;
    EXPECT_EQ(returned.report.message_counts.at(name), original.report.message_counts.at(name)) << name;
  }
  // The simulator stamps k * 0.05 s, e.g. 0.35000000000000003, which a ROS time holds as 0.35.
  ExpectSameRecords(original, returned, false);

  // What came back holds no finer times: a second round trip is exact, times included.
  ASSERT_EQ(RunContextslam("convert " + dir.File("back.clf.gz") + " -o " + dir.File("again.bag")).exit_code, 0);
  ASSERT_EQ(RunContextslam("convert " + dir.File("again.bag") + " -o " + dir.File("again.clf")).exit_code, 0);
  ExpectSameRecords(returned, ReadLog(dir.File("again.clf")), true);
}

TEST(ConvertCommandTest, ARealLogExcerptRoundTripsExactly) {
  TempDir dir;
  ASSERT_EQ(RunContextslam("convert " + kIntelExcerpt + " -o " + dir.File("intel.bag")).exit_code, 0);
  ASSERT_EQ(RunContextslam("convert " + dir.File("intel.bag") + " -o " + dir.File("intel.clf")).exit_code, 0);
  const frontend::CarmenLog original = ReadLog(kIntelExcerpt);
  const frontend::CarmenLog back = ReadLog(dir.File("intel.clf"));
  EXPECT_EQ(back.report.message_counts.at("FLASER"), 1000u);
  ExpectSameRecords(original, back, true);
}

TEST(ConvertCommandTest, ASimulatedRunMapsToTheSameTrajectoryFromItsBag) {
  TempDir dir;
  const std::string log = dir.File("run.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 40 --seed 1").exit_code, 0);
  ASSERT_EQ(RunContextslam("convert " + log + " -o " + dir.File("run.bag")).exit_code, 0);
  for (const char* method : {"rbpf", "fused"}) {
    const std::string from_log = dir.File(std::string("log-") + method);
    const std::string from_bag = dir.File(std::string("bag-") + method);
    ASSERT_EQ(RunContextslam("map " + log + " -o " + from_log + " --method " + method).exit_code, 0);
    const RunResult run = RunContextslam("map " + dir.File("run.bag") + " -o " + from_bag + " --method " + method);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto a = frontend::ParseTum(frontend::ReadWholeFile(from_log + "/trajectory.tum").value(), "a").value();
    const auto b = frontend::ParseTum(frontend::ReadWholeFile(from_bag + "/trajectory.tum").value(), "b").value();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(SameStampToTheNanosecond(a[i].timestamp_s, b[i].timestamp_s)) << method << " pose " << i;
      ASSERT_EQ(a[i].pose.x_m, b[i].pose.x_m) << method << " pose " << i;
      ASSERT_EQ(a[i].pose.y_m, b[i].pose.y_m) << method << " pose " << i;
      ASSERT_EQ(a[i].pose.theta_rad, b[i].pose.theta_rad) << method << " pose " << i;
    }
  }
}

TEST(InfoCommandTest, SummarizesABagAndACarmenLog) {
  TempDir dir;
  const std::string log = dir.File("run.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 20 --seed 1").exit_code, 0);
  ASSERT_EQ(RunContextslam("convert " + log + " -o " + dir.File("run.bag")).exit_code, 0);
  const RunResult bag = RunContextslam("info " + dir.File("run.bag"));
  ASSERT_EQ(bag.exit_code, 0) << bag.output;
  // 20 s at the simulator's 10 Hz laser and 20 Hz odometry, from t = 0.
  EXPECT_THAT(bag.output, AllOf(HasSubstr("format:   ROS 1 bag"), HasSubstr("duration: 20.000 s")));
  EXPECT_THAT(bag.output, HasSubstr("/scan                  sensor_msgs/LaserScan          201      10.00"));
  EXPECT_THAT(bag.output, HasSubstr("/odom                  nav_msgs/Odometry              401      20.00"));
  EXPECT_THAT(bag.output, HasSubstr("/ground_truth          nav_msgs/Odometry              201      10.00"));
  EXPECT_THAT(bag.output, HasSubstr("/context               std_msgs/String                 41       2.00"));
  EXPECT_THAT(bag.output, HasSubstr("laser /scan frame laser: 271 beams, -134.9889 to 134.9889 deg"));
  EXPECT_THAT(bag.output, HasSubstr("ranges 0 to 10 m"));
  const RunResult carmen = RunContextslam("info " + log);
  ASSERT_EQ(carmen.exit_code, 0) << carmen.output;
  EXPECT_THAT(carmen.output, AllOf(HasSubstr("format:   CARMEN log"), HasSubstr("duration: 20.000 s")));
  EXPECT_THAT(carmen.output, HasSubstr("ROBOTLASER1            -                              201      10.00"));
  EXPECT_THAT(carmen.output, HasSubstr("laser ROBOTLASER1: 271 beams, -134.9889 to 134.9889 deg"));
}

TEST(ConvertCommandTest, BadBagsStopWithOneLineAndWriteNothing) {
  TempDir dir;
  const std::string log = dir.File("run.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 20 --seed 1").exit_code, 0);
  ASSERT_EQ(RunContextslam("convert " + log + " -o " + dir.File("run.bag")).exit_code, 0);
  const std::string content = frontend::ReadWholeFile(dir.File("run.bag")).value();
  const std::string truncated = dir.Write("truncated.bag", content.substr(0, content.size() / 2));

  const RunResult map = RunContextslam("map " + truncated + " -o " + dir.File("out"));
  EXPECT_NE(map.exit_code, 0);
  EXPECT_THAT(map.output, AllOf(HasSubstr("contextslam map: " + truncated), Not(HasSubstr("\n\n"))));
  EXPECT_EQ(std::count(map.output.begin(), map.output.end(), '\n'), 1) << map.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("out")));

  const RunResult convert = RunContextslam("convert " + truncated + " -o " + dir.File("out.clf"));
  EXPECT_NE(convert.exit_code, 0);
  EXPECT_EQ(std::count(convert.output.begin(), convert.output.end(), '\n'), 1) << convert.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("out.clf")));

  const RunResult topic =
      RunContextslam("map " + dir.File("run.bag") + " -o " + dir.File("out") + " --scan-topic /base_scan");
  EXPECT_NE(topic.exit_code, 0);
  EXPECT_THAT(topic.output, HasSubstr("no topic /base_scan (--scan-topic); sensor_msgs/LaserScan topics: /scan"));

  const RunResult info = RunContextslam("info " + truncated);
  EXPECT_NE(info.exit_code, 0);
  EXPECT_THAT(info.output, HasSubstr("contextslam info: " + truncated));
}

}  // namespace
}  // namespace contextslam::apps
