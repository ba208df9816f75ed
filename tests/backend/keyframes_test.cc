#include "backend/keyframes.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// 'n' frames 0.1 s apart, driving 0.1 m per frame along x.
std::vector<frontend::StampedPose> Straight(int n) {
  std::vector<frontend::StampedPose> t;
  for (int i = 0; i < n; ++i) t.push_back({0.1 * i, frontend::Pose2(0.1 * i, 0.0, 0.0)});
  return t;
}

TEST(KeyframesTest, EveryHalfMetreAndTheLastFrame) {
  const auto trajectory = Straight(23);
  const std::vector<frontend::SensorFrame> frames(trajectory.size());
  // 0.45 m: every 5th frame, with the floating-point sums of 0.1 kept away from the threshold.
  KeyframeOptions options;
  options.distance_m = 0.45;
  EXPECT_EQ(SelectKeyframes(trajectory, frames, options), (std::vector<std::size_t>{0, 5, 10, 15, 20, 22}));
}

TEST(KeyframesTest, ATurnOnTheSpotAndAContextFrameMakeKeyframes) {
  std::vector<frontend::StampedPose> trajectory;
  for (int i = 0; i < 6; ++i) trajectory.push_back({0.1 * i, frontend::Pose2(0.0, 0.0, 0.1 * i)});
  std::vector<frontend::SensorFrame> frames(trajectory.size());
  frames[2].context.push_back({0.2, "PASTA", {1.0, 0.0, 1.5}});
  KeyframeOptions options;
  options.angle_rad = 0.25;
  // 0: start; 2: context; 5: 0.3 rad from frame 2 and the last frame.
  EXPECT_EQ(SelectKeyframes(trajectory, frames, options), (std::vector<std::size_t>{0, 2, 5}));
  options.at_context = false;
  EXPECT_EQ(SelectKeyframes(trajectory, frames, options), (std::vector<std::size_t>{0, 3, 5}));
}

}  // namespace
}  // namespace contextslam::backend
