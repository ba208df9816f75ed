#include "pipeline/run_limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace contextslam::pipeline {
namespace {

std::vector<frontend::SensorFrame> FramesAt(const std::vector<frontend::Pose2>& poses) {
  std::vector<frontend::SensorFrame> frames(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) frames[i].odometry.pose = poses[i];
  return frames;
}

TEST(RunLimitsTest, TheOdometrysBoundingBoxAndMarginGiveTheLeastMapSize) {
  const auto frames = FramesAt({{0, 0, 0}, {10, 0, 0}, {4, -5, 1}});
  // (10 + 2) × (5 + 2) m at 0.5 m: 24 × 14 cells.
  EXPECT_DOUBLE_EQ(OdometryMapCells(frames, 0.5, 1.0), 24.0 * 14.0);
  EXPECT_DOUBLE_EQ(OdometryMapCells(FramesAt({{3, 3, 0}}), 0.1, 0.0), 1.0);
}

// One absurd pose or setting is refused before anything of the map is allocated.
TEST(RunLimitsTest, AMapBeyondTheLimitIsAnErrorNamingTheLog) {
  RunLimits limits;
  const auto building = FramesAt({{0, 0, 0}, {430, 250, 0}});  // FR-Clinic's size
  EXPECT_FALSE(CheckMapSize("clinic.log", building, 0.05, 30.0, limits).has_value());
  const auto far = FramesAt({{0, 0, 0}, {6e4, 10, 0}});
  const auto error = CheckMapSize("far.log", far, 0.05, 30.0, limits);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->file, "far.log");
  EXPECT_THAT(error->reason, ::testing::HasSubstr("beyond limits.max_map_cells"));
  EXPECT_TRUE(CheckMapSize("fine.log", building, 1e-9, 30.0, limits).has_value());
  limits.max_map_cells = 1e12;
  EXPECT_FALSE(CheckMapSize("far.log", far, 0.05, 30.0, limits).has_value());
}

}  // namespace
}  // namespace contextslam::pipeline
