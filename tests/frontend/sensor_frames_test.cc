#include "frontend/sensor_frames.h"

#include <gtest/gtest.h>

#include "frontend/carmen_log_reader.h"

namespace contextslam::frontend {
namespace {

TEST(SensorFramesTest, OneFramePerScanWithTheContextSinceThePreviousScan) {
  const std::string text =
      "ODOM 0 0 0 0.5 0.1 0 1.0 h 1.0\n"
      "CONTEXT 1 TEA 1 0 2 1.1 h 1.1\n"
      "FLASER 2 1 2 9 9 9 0.5 0 0.1 1.2 h 1.2\n"
      "CONTEXT 2 PASTA 1 1 2 RICE 1 -1 2 1.3 h 1.3\n"
      "CONTEXT 0 1.35 h 1.35\n"
      "FLASER 2 1 2 9 9 9 0.7 0 0.1 1.4 h 1.4\n"
      "CONTEXT 1 LOST 1 0 2 1.5 h 1.5\n"
      "TRUEPOS 1 2 3 4 5 6 1.6 h 1.6\n";
  auto log = ParseCarmenLog(text, "t.log", {});
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  const auto frames = BuildSensorFrames(log.value());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_DOUBLE_EQ(frames[0].timestamp_s, 1.2);
  EXPECT_DOUBLE_EQ(frames[0].odometry.pose.x_m, 0.5);  // the scan's odom fields, not x y theta
  EXPECT_DOUBLE_EQ(frames[0].odometry.tv_mps, 0.5);
  ASSERT_EQ(frames[0].context.size(), 1u);
  EXPECT_EQ(frames[0].context[0].text, "TEA");
  ASSERT_EQ(frames[1].context.size(), 2u);
  EXPECT_EQ(frames[1].context[1].text, "RICE");
  EXPECT_DOUBLE_EQ(frames[1].context[1].position_m.y(), -1.0);
  ASSERT_EQ(TruePoses(log.value()).size(), 1u);
  EXPECT_DOUBLE_EQ(TruePoses(log.value())[0].true_pose.x_m, 1.0);
}

}  // namespace
}  // namespace contextslam::frontend
