#include "frontend/odometry_repair.h"

#include <vector>

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

// Frames along a path driven with speeds 'speeds' (m per step, signed) and a constant turn per
// step; 'unsigned_poses' integrates the poses with |speed| as the faulty logs do.
std::vector<SensorFrame> Drive(const std::vector<double>& speeds, bool unsigned_poses) {
  std::vector<SensorFrame> frames(speeds.size() + 1);
  Pose2 pose(1.0, -2.0, 0.5);
  frames[0].odometry.pose = pose;
  frames[0].odometry.tv_mps = speeds.empty() ? 0.0 : speeds[0];
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double along = unsigned_poses ? std::abs(speeds[i]) : speeds[i];
    pose = pose.Compose(Pose2(along, 0.0, 0.05));
    frames[i + 1].odometry.pose = pose;
    frames[i + 1].odometry.tv_mps = speeds[i] * 10.0;  // 10 Hz
  }
  return frames;
}

void ExpectSamePoses(const std::vector<SensorFrame>& a, const std::vector<SensorFrame>& b, double tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].odometry.pose.x_m, b[i].odometry.pose.x_m, tolerance) << i;
    EXPECT_NEAR(a[i].odometry.pose.y_m, b[i].odometry.pose.y_m, tolerance) << i;
    EXPECT_NEAR(NormalizeAngle(a[i].odometry.pose.theta_rad - b[i].odometry.pose.theta_rad), 0.0, tolerance) << i;
  }
}

const std::vector<double> kForwardBackForward = {0.1, 0.1, 0.1, -0.1, -0.1, -0.1, -0.1, 0.1, 0.1};

TEST(OdometryRepairTest, UnsignedReversingBecomesTheSignedPath) {
  std::vector<SensorFrame> faulty = Drive(kForwardBackForward, true);
  const std::vector<SensorFrame> truth = Drive(kForwardBackForward, false);
  // Before the repair the faulty path runs away: it ends 0.8 m further along than the truth.
  EXPECT_GT((faulty.back().odometry.pose.Translation() - truth.back().odometry.pose.Translation()).norm(), 0.7);
  EXPECT_EQ(MirrorUnsignedReversing(&faulty), 4u);
  ExpectSamePoses(faulty, truth, 1e-12);
}

TEST(OdometryRepairTest, ConsistentOdometryIsLeftBitForBit) {
  for (const bool reversing : {false, true}) {
    const std::vector<double> speeds = reversing ? kForwardBackForward : std::vector<double>(9, 0.1);
    std::vector<SensorFrame> frames = Drive(speeds, false);  // signed poses: nothing to repair
    const std::vector<SensorFrame> original = frames;
    EXPECT_EQ(MirrorUnsignedReversing(&frames), 0u);
    ExpectSamePoses(frames, original, 0.0);
  }
}

TEST(OdometryRepairTest, FramesBeforeTheFirstRepairKeepTheirPoses) {
  std::vector<SensorFrame> frames = Drive(kForwardBackForward, true);
  const std::vector<SensorFrame> original = frames;
  MirrorUnsignedReversing(&frames);
  for (std::size_t i = 0; i <= 3; ++i) {
    EXPECT_EQ(frames[i].odometry.pose.x_m, original[i].odometry.pose.x_m);
    EXPECT_EQ(frames[i].odometry.pose.theta_rad, original[i].odometry.pose.theta_rad);
  }
  EXPECT_NE(frames[4].odometry.pose.x_m, original[4].odometry.pose.x_m);
}

}  // namespace
}  // namespace contextslam::frontend
