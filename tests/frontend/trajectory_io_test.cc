#include "frontend/trajectory_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

TEST(TrajectoryIoTest, WritesTumWithHeadingAsQuaternionAboutZ) {
  const std::string text = FormatTum({{976052857.337284, Pose2(1.0, -2.0, M_PI / 2.0)}});
  // q = (0, 0, sin(pi/4), cos(pi/4)); microseconds kept.
  EXPECT_EQ(text, "976052857.337284 1.000000 -2.000000 0 0 0 0.707106781 0.707106781\n");
}

TEST(TrajectoryIoTest, ReadsBackWhatItWrites) {
  const std::vector<StampedPose> poses = {{1.5, Pose2(0.1, 0.2, 3.1)}, {2.5, Pose2(-4.0, 5.0, -3.1)}};
  auto read = ParseTum("# comment\n" + FormatTum(poses), "t.tum");
  ASSERT_TRUE(read.ok());
  ASSERT_EQ(read.value().size(), 2u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(read.value()[i].timestamp_s, poses[i].timestamp_s, 1e-9);
    EXPECT_NEAR(read.value()[i].pose.x_m, poses[i].pose.x_m, 1e-6);
    EXPECT_NEAR(read.value()[i].pose.theta_rad, poses[i].pose.theta_rad, 1e-8);
  }
}

TEST(TrajectoryIoTest, RejectsShortLinesWithTheirNumber) {
  auto read = ParseTum("1 2 3 4 5 6 7 8\n1 2 3\n", "t.tum");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().line, 2u);
}

TEST(TrajectoryIoTest, RejectsTrailingTextAndReadsCarriageReturnLineEnds) {
  auto trailing = ParseTum("1 0 0 0 0 0 0 1 extra\n", "t.tum");
  ASSERT_FALSE(trailing.ok());
  EXPECT_THAT(trailing.error().ToString(), ::testing::HasSubstr("t.tum:1: TUM line has more than 8 columns"));
  EXPECT_FALSE(ParseTum("1 0 0 0 0 0 0 1x\n", "t.tum").ok());
  auto mac = ParseTum("1 0 0 0 0 0 0 1\r2 1 0 0 0 0 0 1\r", "mac.tum");
  ASSERT_TRUE(mac.ok()) << mac.error().ToString();
  EXPECT_EQ(mac.value().size(), 2u);
  auto windows = ParseTum("1 0 0 0 0 0 0 1\r\n2 1 0 0 0 0 0 1\r\n", "dos.tum");
  ASSERT_TRUE(windows.ok());
  EXPECT_EQ(windows.value().size(), 2u);
}

}  // namespace
}  // namespace contextslam::frontend
