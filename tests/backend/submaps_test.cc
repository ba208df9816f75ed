#include "backend/submaps.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/synthetic_room.h"

namespace contextslam::backend {
namespace {

TEST(SubmapsTest, RunsOfKeyframesSharingTheirBoundaryInTheAnchorsFrame) {
  // 9 frames, all keyframes; 4 keyframes per submap: [0, 4], [4, 8].
  std::vector<frontend::SensorFrame> frames(9);
  std::vector<frontend::StampedPose> trajectory;
  std::vector<std::size_t> keyframes;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const frontend::Pose2 pose(1.0 + 0.3 * static_cast<double>(i), 1.5, 0.1);
    frames[i].scan = testing::SyntheticScan(pose, 0.0, i);
    trajectory.push_back({0.1 * static_cast<double>(i), pose});
    keyframes.push_back(i);
  }
  SubmapOptions options;
  options.keyframes = 4;
  const std::vector<Submap> submaps = BuildSubmaps(frames, trajectory, keyframes, options, {}, {});
  ASSERT_EQ(submaps.size(), 2u);
  EXPECT_EQ(submaps[0].first_keyframe, 0u);
  EXPECT_EQ(submaps[0].last_keyframe, 4u);
  EXPECT_EQ(submaps[1].first_keyframe, 4u);
  EXPECT_EQ(submaps[1].last_keyframe, 8u);
  // The room's corner (0, 0) in the second submap's frame: the anchor is frame 4 at (2.2, 1.5, 0.1).
  const Eigen::Vector2d corner = trajectory[4].pose.Inverse().TransformPoint({0.0, 0.0});
  EXPECT_GT(submaps[1].grid.LogOdds(submaps[1].grid.WorldToCell(corner + Eigen::Vector2d(0.01, 0.01))), 0.0f);
  EXPECT_FLOAT_EQ(submaps[1].field.At(corner + Eigen::Vector2d(0.01, 0.01)), 1.0f);
}

}  // namespace
}  // namespace contextslam::backend
