#include "mapping/dead_reckoning_mapper.h"

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

TEST(DeadReckoningMapperTest, IntegratesEachScanAtItsOdometryPose) {
  // Two frames facing a wall 1 m ahead, from x = 0 and x = 0.5: the wall stays at x = 1.
  std::vector<frontend::SensorFrame> frames(2);
  for (int i = 0; i < 2; ++i) {
    frames[i].timestamp_s = i;
    frames[i].odometry.pose = frontend::Pose2(0.025 + 0.5 * i, 0.025, 0.0);
    frames[i].scan.ranges_m = {static_cast<float>(1.0 - 0.5 * i)};
    frames[i].scan.range_max_m = 10.0;
  }
  std::size_t calls = 0;
  const MappingResult result = MapByDeadReckoning(frames, {}, {}, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, 2u);
    EXPECT_EQ(done, calls);
  });
  EXPECT_EQ(calls, 2u);
  ASSERT_EQ(result.trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(result.trajectory[1].pose.x_m, 0.525);
  EXPECT_DOUBLE_EQ(result.trajectory[1].timestamp_s, 1.0);
  // Hit twice: two hit increments.
  EXPECT_NEAR(result.grid.LogOdds({20, 0}), 2 * 0.847, 1e-5);
  EXPECT_LT(result.grid.LogOdds({15, 0}), 0.0f);
}

}  // namespace
}  // namespace contextslam::mapping
