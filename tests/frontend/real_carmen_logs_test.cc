// Reads the real logs of ../shared/data/carmen/ and checks the counts its README gives.
// Skips when the folder is absent (a user's fresh clone).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/carmen_log_reader.h"
#include "frontend/odometry_repair.h"
#include "frontend/sensor_frames.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

std::string CarmenFile(const std::string& name) {
  const std::string dir = testing::SharedDataDir();
  return dir.empty() ? "" : dir + "/carmen/" + name;
}

#define SKIP_WITHOUT(path) \
  if ((path).empty()) GTEST_SKIP() << "../shared/data/carmen is absent: real-log test skipped"

TEST(RealCarmenLogsTest, IntelCountsAndQuirks) {
  const std::string path = CarmenFile("intel.clf.gz");
  SKIP_WITHOUT(path);
  auto log = ReadCarmenLog(path, {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const CarmenReadReport& r = log.value().report;
  EXPECT_EQ(r.message_counts.at("FLASER"), 13631u);
  EXPECT_EQ(r.message_counts.at("ODOM"), 26915u);
  EXPECT_EQ(r.comment_lines, 7u);
  EXPECT_TRUE(r.bad_lines.empty());
  // Intel's scan stamps step back 631 times, by up to 0.9 s.
  EXPECT_EQ(r.backward_jumps.at("FLASER"), 631u);
  EXPECT_GT(r.max_backward_jump_s.at("FLASER"), 0.85);
  EXPECT_LT(r.max_backward_jump_s.at("FLASER"), 0.9);
  for (std::size_t i = 1; i < log.value().messages.size(); ++i) {
    ASSERT_LE(MessageTime(log.value().messages[i - 1]), MessageTime(log.value().messages[i])) << i;
  }
  const auto frames = BuildSensorFrames(log.value());
  ASSERT_EQ(frames.size(), 13631u);
  EXPECT_NEAR(frames.back().timestamp_s - frames.front().timestamp_s, 2691.3, 0.05);
  // 68,313 of 2,453,580 readings are Intel's 81.83 m no-return.
  std::size_t readings = 0, no_returns = 0;
  for (const auto& f : frames) {
    readings += f.scan.size();
    for (std::size_t i = 0; i < f.scan.size(); ++i) no_returns += f.scan.IsNoReturn(i);
  }
  EXPECT_EQ(readings, 2453580u);
  EXPECT_EQ(no_returns, 68313u);
}

TEST(RealCarmenLogsTest, IntelInStrictModeStopsAtTheFirstBackwardScan) {
  const std::string path = CarmenFile("intel.clf.gz");
  SKIP_WITHOUT(path);
  CarmenReadOptions options;
  options.strict = true;
  auto log = ReadCarmenLog(path, options);
  ASSERT_FALSE(log.ok());
  EXPECT_GT(log.error().line, 7u);
}

TEST(RealCarmenLogsTest, Fr079CountsAndScansStampedBeforeTheirOdometry) {
  const std::string path = CarmenFile("fr079.clf.gz");
  SKIP_WITHOUT(path);
  auto log = ReadCarmenLog(path, {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const CarmenReadReport& r = log.value().report;
  EXPECT_EQ(r.message_counts.at("FLASER"), 4934u);
  EXPECT_EQ(r.message_counts.at("ODOM"), 8951u);
  // Within each stream FR079 is in order; across streams nearly every scan moves before the
  // ODOM line above it.
  EXPECT_EQ(r.backward_jumps.count("FLASER"), 0u);
  EXPECT_GE(r.reordered_messages, 4932u);
  const auto frames = BuildSensorFrames(log.value());
  ASSERT_EQ(frames.size(), 4934u);
  EXPECT_EQ(frames.front().scan.size(), 360u);
  std::size_t no_returns = 0;
  for (const auto& f : frames) {
    for (std::size_t i = 0; i < f.scan.size(); ++i) no_returns += f.scan.IsNoReturn(i);
  }
  EXPECT_EQ(no_returns, 36881u);
}

// FR079's odometry poses move forward while its velocity says the robot backs up (315 of its
// ODOM increments, counted with awk over the raw lines); Intel's velocity is never negative.
// After the repair no frame-to-frame increment contradicts the velocity's sign any more.
TEST(RealCarmenLogsTest, Fr079ReversingOdometryIsMirroredAndIntelIsLeftAlone) {
  for (const std::string name : {"fr079.clf.gz", "intel.clf.gz"}) {
    const std::string path = CarmenFile(name);
    SKIP_WITHOUT(path);
    auto log = ReadCarmenLog(path, {});
    ASSERT_TRUE(log.ok()) << log.error().ToString();
    std::vector<SensorFrame> frames = BuildSensorFrames(log.value());
    const std::size_t mirrored = MirrorUnsignedReversing(&frames);
    if (name == "intel.clf.gz") {
      EXPECT_EQ(mirrored, 0u);
      continue;
    }
    EXPECT_GT(mirrored, 100u);
    std::size_t contradicting = 0, reversing = 0;
    for (std::size_t i = 1; i < frames.size(); ++i) {
      if (frames[i].odometry.tv_mps >= 0.0) continue;
      ++reversing;
      // Re-chaining the poses rounds: a mirrored step of a few nanometres may come out positive.
      contradicting += frames[i - 1].odometry.pose.Between(frames[i].odometry.pose).x_m > 1e-9;
    }
    EXPECT_GE(reversing, mirrored);
    EXPECT_EQ(contradicting, 0u);
  }
}

TEST(RealCarmenLogsTest, CorrectedLogsWithParamAndNeffLines) {
  const std::string path = CarmenFile("freiburg-079-corrected.log.gz");
  SKIP_WITHOUT(path);
  // The corrected logs insert ODOM lines stamped 0 after each scan: far outside any reorder
  // window, so they are read in file order.
  CarmenReadOptions file_order;
  file_order.file_order = true;
  EXPECT_FALSE(ReadCarmenLog(path, {}).ok());
  auto log = ReadCarmenLog(path, file_order);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const CarmenReadReport& r = log.value().report;
  EXPECT_EQ(r.message_counts.at("FLASER"), 4791u);
  EXPECT_EQ(r.message_counts.at("ODOM"), 9725u);
  EXPECT_EQ(r.message_counts.at("PARAM"), 187u);
  EXPECT_EQ(log.value().params.size(), 187u);
  EXPECT_EQ(r.skipped_types.at("NEFF"), 4791u);

  auto intel = ReadCarmenLog(CarmenFile("intel-corrected.log.gz"), file_order);
  ASSERT_TRUE(intel.ok()) << intel.error().ToString();
  EXPECT_EQ(intel.value().report.message_counts.at("FLASER"), 910u);
  EXPECT_EQ(intel.value().report.message_counts.at("ODOM"), 14541u);
  EXPECT_EQ(intel.value().report.skipped_types.at("NEFF"), 910u);
}

}  // namespace
}  // namespace contextslam::frontend
