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
  std::vector<Submap> submaps = BuildSubmaps(frames, trajectory, keyframes, options, {}, {});
  ASSERT_EQ(submaps.size(), 2u);
  EXPECT_EQ(submaps[0].first_keyframe, 0u);
  EXPECT_EQ(submaps[0].last_keyframe, 4u);
  EXPECT_EQ(submaps[1].first_keyframe, 4u);
  EXPECT_EQ(submaps[1].last_keyframe, 8u);
  // No field until a search asks for one.
  EXPECT_FALSE(submaps[0].field.has_value());
  EXPECT_FALSE(submaps[1].field.has_value());
  // The room's corner (0, 0) in the second submap's frame: the anchor is frame 4 at (2.2, 1.5, 0.1).
  const Eigen::Vector2d corner = trajectory[4].pose.Inverse().TransformPoint({0.0, 0.0});
  const mapping::OccupancyGrid grid = submaps[1].hits.ToGrid();
  EXPECT_GT(grid.LogOdds(grid.WorldToCell(corner + Eigen::Vector2d(0.01, 0.01))), 0.0f);
  EXPECT_FLOAT_EQ(FieldOf(submaps[1]).At(corner + Eigen::Vector2d(0.01, 0.01)), 1.0f);
}

TEST(SubmapsTest, HoldOnlyTheKeyframesScansWhenTold) {
  // Frames 0 and 2 are keyframes; frame 1 between them is placed 0.525 m off in y, so its walls
  // land where the keyframes saw open floor (the bottom wall y = 0 at the centre of a cell row).
  std::vector<frontend::SensorFrame> frames(3);
  std::vector<frontend::StampedPose> trajectory;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const frontend::Pose2 pose(1.5 + 0.5 * static_cast<double>(i), 1.5, 0.0);
    frames[i].scan = testing::SyntheticScan(pose, 0.0, i);
    trajectory.push_back({0.1 * static_cast<double>(i), i == 1 ? frontend::Pose2(2.0, 2.025, 0.0) : pose});
  }
  const std::vector<std::size_t> keyframes = {0, 2};
  // The wall y = 0 as frame 1's wrong pose puts it, in the anchor's frame (frame 0's pose).
  const Eigen::Vector2d shifted_wall = trajectory[0].pose.Inverse().TransformPoint({2.025, 0.525});
  SubmapOptions options;
  options.keyframe_scans_only = true;
  std::vector<Submap> keyframes_only = BuildSubmaps(frames, trajectory, keyframes, options, {}, {});
  ASSERT_EQ(keyframes_only.size(), 1u);
  // Open floor to the keyframes: known, and half a metre from their wall.
  EXPECT_GE(FieldOf(keyframes_only[0]).At(shifted_wall), 0.0f);
  EXPECT_LT(FieldOf(keyframes_only[0]).At(shifted_wall), 0.01f);
  EXPECT_EQ(keyframes_only[0].hits.ToGrid().Cell(keyframes_only[0].hits.ToGrid().WorldToCell(shifted_wall)).hits, 0);
  options.keyframe_scans_only = false;
  std::vector<Submap> every_frame = BuildSubmaps(frames, trajectory, keyframes, options, {}, {});
  const mapping::OccupancyGrid grid = every_frame[0].hits.ToGrid();
  EXPECT_GT(grid.LogOdds(grid.WorldToCell(shifted_wall)), 0.0f);
  EXPECT_FLOAT_EQ(FieldOf(every_frame[0]).At(shifted_wall), 1.0f);
}

}  // namespace
}  // namespace contextslam::backend
