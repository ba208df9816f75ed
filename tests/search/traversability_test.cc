#include "search/traversability.h"

#include <gtest/gtest.h>

#include "tests/search/room_raster.h"

namespace contextslam::search {
namespace {

// A 2 x 2 m room at 5 cm; its left wall is column 0, whose cells end at x = 0.05 m. The robot
// needs 0.25 + 0.1 m of clearance.
TEST(TraversabilityMapTest, CellNextToWallIsNotTraversableOneFarAwayIs) {
  const TraversabilityMap map(testing::Room(40, 40));
  EXPECT_DOUBLE_EQ(map.required_clearance_m(), 0.35);
  const Eigen::Vector2d next_to_wall(0.075, 1.0);  // the cell beside the wall
  const Eigen::Vector2d away(0.05 + 0.4, 1.0);     // 0.4 m from the wall's face
  EXPECT_FALSE(map.IsTraversable(next_to_wall));
  EXPECT_NEAR(map.ClearanceM(next_to_wall), 0.025, 1e-6);
  EXPECT_TRUE(map.IsTraversable(away));
  EXPECT_NEAR(map.ClearanceM(away), 0.4, 0.026);
  EXPECT_TRUE(map.IsTraversable({1.0, 1.0}));
  EXPECT_EQ(map.ClearanceM({-1.0, 1.0}), 0.0);  // outside the raster
}

TEST(TraversabilityMapTest, UnknownBlocksUnlessUnknownIsFree) {
  GridRaster raster = testing::Room(40, 80);
  testing::Fill(&raster, 10, 40, 20, 10, kUnknown);  // x in [2.0, 2.5), y in [0.5, 1.5)
  const Eigen::Vector2d beside_unknown(1.9, 1.0);    // 0.1 m from its face
  EXPECT_FALSE(TraversabilityMap(raster).IsTraversable(beside_unknown));
  TraversabilityOptions options;
  options.unknown_is_free = true;
  const TraversabilityMap optimistic(raster, options);
  EXPECT_TRUE(optimistic.IsTraversable(beside_unknown));
  EXPECT_TRUE(optimistic.IsTraversable({2.25, 1.0}));  // inside the unknown patch
}

TEST(TraversabilityMapTest, UnknownBeyondTheRasterBlocks) {
  GridRaster raster = testing::Room(40, 40);
  raster.state.setTo(kFree);  // no walls: only the raster's edge bounds the room
  EXPECT_FALSE(TraversabilityMap(raster).IsTraversable({0.1, 1.0}));
  TraversabilityOptions options;
  options.unknown_is_free = true;
  EXPECT_TRUE(TraversabilityMap(raster, options).IsTraversable({0.1, 1.0}));
}

TEST(TraversabilityMapTest, SegmentThroughAWallIsNotTraversable) {
  GridRaster raster = testing::Room(60, 80);
  testing::Fill(&raster, 0, 40, 30, 2, kOccupied);  // a wall at x = 2 m, open above y = 1.5 m
  const TraversabilityMap map(raster);
  EXPECT_FALSE(map.SegmentTraversable({1.0, 0.8}, {3.0, 0.8}));
  EXPECT_TRUE(map.SegmentTraversable({1.0, 2.0}, {3.0, 2.0}));
  EXPECT_TRUE(map.SegmentTraversable({3.0, 2.0}, {1.0, 2.2}));   // either way
  EXPECT_FALSE(map.SegmentTraversable({1.0, 1.0}, {3.0, 2.2}));  // diagonally through the wall's end
}

// A segment that only grazes the corner of a blocking pixel, between the points a sampler at
// half-cell steps would look at, is not traversable.
TEST(TraversabilityMapTest, SegmentGrazingAPixelCornerIsNotTraversable) {
  GridRaster raster = testing::Room(4, 4, 1.0);  // 1 m cells, the inner 2 x 2 free
  raster.state(2, 2) = kOccupied;                // x, y in [2, 3): an L of free cells is left
  TraversabilityOptions options;
  options.robot_radius_m = 0.1;
  options.safety_margin_m = 0.0;
  const TraversabilityMap map(raster, options);
  // x + y = 4.15 cuts the corner x, y in [2, 2.15] off the blocking cell; samples every 0.5 m
  // along it fall at x = 1.91 and 2.24, both in free cells.
  EXPECT_FALSE(map.SegmentTraversable({1.25, 2.9}, {2.9, 1.25}));
  EXPECT_TRUE(map.SegmentTraversable({1.25, 2.6}, {2.6, 1.25}));  // x + y = 3.85 passes the corner
}

TEST(TraversabilityMapTest, NearestTraversableMovesOffTheWall) {
  const TraversabilityMap map(testing::Room(40, 40));
  Eigen::Vector2d nearest;
  ASSERT_TRUE(map.NearestTraversable({0.1, 1.0}, 0.5, &nearest));
  EXPECT_TRUE(map.IsTraversable(nearest));
  EXPECT_NEAR(nearest.y(), 1.0, 0.05);
  EXPECT_LT(nearest.x(), 0.45);
  EXPECT_FALSE(map.NearestTraversable({0.1, 1.0}, 0.1, &nearest));
}

}  // namespace
}  // namespace contextslam::search
