#include "frontend/perception/frame_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend::perception {
namespace {

using ::testing::HasSubstr;

TEST(FrameFolderTest, ListsFramesInTimeOrderWithTheirDepth) {
  testing::TempDir dir;
  dir.Write("10.5.png", "");
  dir.Write("9.25.png", "");
  dir.Write("10.5.depth.png", "");
  dir.Write("intrinsics.yaml", "");
  const auto frames = ListCameraFrames(dir.path().string());
  ASSERT_TRUE(frames.ok()) << frames.error().ToString();
  ASSERT_EQ(frames.value().size(), 2u);
  EXPECT_EQ(frames.value()[0].timestamp_s, 9.25);
  EXPECT_FALSE(frames.value()[0].depth_path);
  EXPECT_EQ(frames.value()[1].timestamp_s, 10.5);
  EXPECT_THAT(frames.value()[1].colour_path, HasSubstr("10.5.png"));
  ASSERT_TRUE(frames.value()[1].depth_path);
  EXPECT_THAT(*frames.value()[1].depth_path, HasSubstr("10.5.depth.png"));
}

TEST(FrameFolderTest, BadNamesOrphanDepthAndEmptyFoldersAreErrors) {
  testing::TempDir dir;
  EXPECT_THAT(ListCameraFrames(dir.File("none")).error().ToString(), HasSubstr("not a folder"));
  EXPECT_THAT(ListCameraFrames(dir.path().string()).error().ToString(), HasSubstr("no frames"));
  dir.Write("3.depth.png", "");
  EXPECT_THAT(ListCameraFrames(dir.path().string()).error().ToString(), HasSubstr("without a colour image"));
  dir.Write("3.png", "");
  dir.Write("frame-a.png", "");
  EXPECT_THAT(ListCameraFrames(dir.path().string()).error().ToString(), HasSubstr("frame-a.png: a frame's name"));
}

}  // namespace
}  // namespace contextslam::frontend::perception
