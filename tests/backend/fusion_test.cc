#include "backend/fusion.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// Five frames along x, keyframes at 0, 2 and 4.
std::vector<frontend::StampedPose> Filter() {
  std::vector<frontend::StampedPose> t;
  for (int i = 0; i < 5; ++i) t.push_back({1.0 * i, frontend::Pose2(0.5 * i, 0.0, 0.0)});
  return t;
}

TEST(InterpolateFromKeyframesTest, UnmovedKeyframesGiveTheFilterTrajectoryBack) {
  const auto filter = Filter();
  const std::vector<Se2Vertex> keyframes = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.0, 0.0}, {2, 2.0, 0.0, 0.0}};
  const auto t = InterpolateFromKeyframes(filter, {0, 2, 4}, keyframes);
  ASSERT_EQ(t.size(), filter.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].timestamp_s, filter[i].timestamp_s);
    EXPECT_NEAR(t[i].pose.x_m, filter[i].pose.x_m, 1e-12);
    EXPECT_NEAR(t[i].pose.y_m, 0.0, 1e-12);
  }
}

TEST(InterpolateFromKeyframesTest, FramesBetweenKeyframesBlendTheTwoCorrections) {
  const auto filter = Filter();
  // Keyframe 1 moved up by 0.2 m, keyframe 2 by 0.4 m; frame 1 is halfway between 0 and 1,
  // frame 3 halfway between 1 and 2.
  const std::vector<Se2Vertex> keyframes = {{0, 0.0, 0.0, 0.0}, {1, 1.0, 0.2, 0.0}, {2, 2.0, 0.4, 0.0}};
  const auto t = InterpolateFromKeyframes(filter, {0, 2, 4}, keyframes);
  EXPECT_NEAR(t[1].pose.y_m, 0.1, 1e-12);
  EXPECT_NEAR(t[2].pose.y_m, 0.2, 1e-12);
  EXPECT_NEAR(t[3].pose.y_m, 0.3, 1e-12);
  EXPECT_NEAR(t[4].pose.y_m, 0.4, 1e-12);
  EXPECT_NEAR(t[3].pose.x_m, 1.5, 1e-12);
}

TEST(FuseFilterResultTest, ATrajectoryOfTheWrongLengthIsAnError) {
  const std::vector<frontend::SensorFrame> frames(3);
  const auto fused = FuseFilterResult(frames, Filter(), mapping::ScanMatcher{mapping::ScanMatcherOptions{}}, {}, {}, {});
  ASSERT_FALSE(fused.ok());
  EXPECT_NE(fused.error().ToString().find("one pose per frame"), std::string::npos);
}

}  // namespace
}  // namespace contextslam::backend
