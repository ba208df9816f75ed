#include "backend/smooth_scan_refinement.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/synthetic_room.h"

namespace contextslam::backend {
namespace {

using frontend::Pose2;

const Pose2 kTruth(2.8, 1.8, 0.2);

// One frame whose scan is taken at kTruth (0.01 m range noise) and whose pose starts at 'start'.
std::vector<frontend::StampedPose> RefineFrom(const Pose2& start, const SmoothRefinementOptions& options) {
  std::vector<frontend::SensorFrame> frames(1);
  frames[0].scan = testing::SyntheticScan(kTruth, 0.01, 7);
  std::vector<frontend::StampedPose> trajectory = {{0.0, start}};
  RefineScansOnMap(frames, testing::RoomMap(), mapping::ScanMatcherOptions{}, options, &trajectory);
  return trajectory;
}

TEST(SmoothScanRefinementTest, AlignsAScanToBelowACell) {
  const Pose2 refined = RefineFrom({2.84, 1.77, 0.22}, {}).front().pose;
  // The objective is smooth, so the optimum sits where the walls are: within the range noise
  // (0.01 m) and the map's own blur, well inside a 0.05 m cell. The hill-climbing matcher on the
  // same scene is only good to a quarter step (0.0125 m, 0.0125 rad).
  EXPECT_NEAR(refined.x_m, kTruth.x_m, 0.01);
  EXPECT_NEAR(refined.y_m, kTruth.y_m, 0.01);
  EXPECT_NEAR(frontend::NormalizeAngle(refined.theta_rad - kTruth.theta_rad), 0.0, 0.005);
}

TEST(SmoothScanRefinementTest, KeepsTheStartWhenTheOptimumIsBeyondTheLimits) {
  SmoothRefinementOptions options;
  options.max_shift_m = 0.01;  // the true pose is 0.05 m away
  const Pose2 start(2.84, 1.77, 0.22);
  const Pose2 kept = RefineFrom(start, options).front().pose;
  EXPECT_EQ(kept.x_m, start.x_m);
  EXPECT_EQ(kept.y_m, start.y_m);
  options.enabled = false;
  EXPECT_EQ(RefineFrom(start, options).front().pose.theta_rad, start.theta_rad);
}

TEST(SmoothScanRefinementTest, AScanPlacedFarOffIsRecoveredFromItsNeighbourAndTheOdometry) {
  // Frame 0 sits at its true pose; frame 1 was taken 0.4 m further on (so says the odometry)
  // but its pose is 0.3 m off, beyond what the alignment may move it by itself.
  const Pose2 first(2.4, 1.8, 0.2);
  std::vector<frontend::SensorFrame> frames(2);
  frames[0].scan = testing::SyntheticScan(first, 0.01, 5);
  frames[1].scan = testing::SyntheticScan(kTruth, 0.01, 7);
  frames[0].odometry.pose = {10.0, 5.0, 1.0};
  frames[1].odometry.pose = frames[0].odometry.pose.Compose(first.Between(kTruth));
  std::vector<frontend::StampedPose> trajectory = {{0.0, first}, {0.1, Pose2(2.8, 2.1, 0.2)}};
  RefineScansOnMap(frames, testing::RoomMap(), mapping::ScanMatcherOptions{}, {}, &trajectory);
  EXPECT_NEAR(trajectory[1].pose.x_m, kTruth.x_m, 0.01);
  EXPECT_NEAR(trajectory[1].pose.y_m, kTruth.y_m, 0.01);
  EXPECT_NEAR(trajectory[0].pose.x_m, first.x_m, 0.01);  // and the neighbour stays
}

TEST(SmoothScanRefinementTest, AScanTooFarOffForTheAlignmentIsRecoveredBySearchingAroundIt) {
  // 0.15 m and 0.03 rad off: beyond what the alignment may move a scan (0.1 m), within the
  // recovery's search window (0.2 m, 0.05 rad). No neighbours to start from.
  const Pose2 start(kTruth.x_m + 0.15, kTruth.y_m - 0.05, kTruth.theta_rad + 0.03);
  const Pose2 recovered = RefineFrom(start, {}).front().pose;
  EXPECT_NEAR(recovered.x_m, kTruth.x_m, 0.01);
  EXPECT_NEAR(recovered.y_m, kTruth.y_m, 0.01);
  EXPECT_NEAR(frontend::NormalizeAngle(recovered.theta_rad - kTruth.theta_rad), 0.0, 0.005);
  // Without the recovery the scan stays where it was.
  SmoothRefinementOptions off;
  off.recovery_below = 0.0;
  const Pose2 kept = RefineFrom(start, off).front().pose;
  EXPECT_EQ(kept.x_m, start.x_m);
  EXPECT_EQ(kept.y_m, start.y_m);
}

}  // namespace
}  // namespace contextslam::backend
