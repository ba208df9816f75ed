#include "search/frontiers.h"

#include <gtest/gtest.h>

#include "tests/search/raster_drawing.h"

namespace contextslam::search {
namespace {

using testing::Fill;
using testing::MakeRaster;

bool IsFreeAndNextToCluster(const GridRaster& raster, const Frontier& frontier) {
  int row = 0, col = 0;
  raster.ToPixel(frontier.goal_m, &row, &col);
  if (raster.At(row, col) != kFree) return false;
  for (const Eigen::Vector2d& cell : frontier.cells_m) {
    if (std::abs((cell - frontier.goal_m).x()) + std::abs((cell - frontier.goal_m).y()) < 1.01 * raster.resolution_m) {
      return true;
    }
  }
  return false;
}

// A free room 20 x 30 cells in unknown space, with two gaps in its occupied wall: a long one
// (10 cells) on the right, a short one (3 cells) at the top, and a diagonal-only contact.
GridRaster RoomWithGaps() {
  GridRaster raster = MakeRaster(40, 50, kUnknown);
  Fill(&raster, 5, 27, 5, 37, kOccupied);
  Fill(&raster, 6, 26, 6, 36, kFree);
  Fill(&raster, 10, 20, 36, 37, kUnknown);  // right gap: 10 frontier cells
  Fill(&raster, 26, 27, 15, 18, kUnknown);  // top gap: 3 cells, below min_size
  return raster;
}

TEST(FindFrontiers, ClustersUnknownCellsNextToFreeOnes) {
  const GridRaster raster = RoomWithGaps();
  FrontierOptions options;
  options.wall_reach_cells = 0;  // Yamauchi's definition alone
  options.min_size_cells = 1;
  const std::vector<Frontier> frontiers = FindFrontiers(raster, options);
  ASSERT_EQ(frontiers.size(), 2u);
  std::vector<std::size_t> sizes = {frontiers[0].cells_m.size(), frontiers[1].cells_m.size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes[0], 3u);
  EXPECT_EQ(sizes[1], 10u);
}

TEST(FindFrontiers, DropsSmallClustersAndPutsTheGoalOnAdjacentFreeSpace) {
  const GridRaster raster = RoomWithGaps();
  FrontierOptions options;
  options.wall_reach_cells = 0;  // Yamauchi's definition alone
  options.min_size_cells = 8;
  const std::vector<Frontier> frontiers = FindFrontiers(raster, options);
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& right = frontiers[0];
  EXPECT_EQ(right.cells_m.size(), 10u);
  EXPECT_NEAR(right.centroid_m.x(), raster.Center(0, 36).x(), 1e-9);
  EXPECT_NEAR(right.centroid_m.y(), (raster.Center(10, 0).y() + raster.Center(19, 0).y()) / 2.0, 1e-9);
  EXPECT_TRUE(IsFreeAndNextToCluster(raster, right));
  EXPECT_NEAR(right.goal_m.x(), raster.Center(0, 35).x(), 1e-9);
  EXPECT_NEAR(right.goal_m.y(), right.centroid_m.y(), raster.resolution_m);
}

TEST(FindFrontiers, UnknownCellsTouchingFreeOnlyDiagonallyAreNoFrontier) {
  GridRaster raster = MakeRaster(10, 10, kOccupied);
  raster.state(4, 4) = kFree;
  raster.state(5, 5) = kUnknown;
  FrontierOptions options;
  options.wall_reach_cells = 0;  // Yamauchi's definition alone
  options.min_size_cells = 1;
  EXPECT_TRUE(FindFrontiers(raster, options).empty());
  raster.state(4, 5) = kUnknown;
  EXPECT_EQ(FindFrontiers(raster, options).size(), 1u);
}

TEST(FindFrontiers, EightConnectedCellsFormOneCluster) {
  GridRaster raster = MakeRaster(10, 10, kFree);
  raster.state(2, 2) = kUnknown;
  raster.state(3, 3) = kUnknown;  // diagonal to (2, 2)
  raster.state(7, 7) = kUnknown;
  FrontierOptions options;
  options.wall_reach_cells = 0;  // Yamauchi's definition alone
  options.min_size_cells = 1;
  const std::vector<Frontier> frontiers = FindFrontiers(raster, options);
  ASSERT_EQ(frontiers.size(), 2u);
  EXPECT_EQ(frontiers[0].cells_m.size() + frontiers[1].cells_m.size(), 3u);
}

TEST(FrontierBlacklist, BlacklistsAfterRepeatedFailuresNearAGoalForAWhileUntilCleared) {
  FrontierBlacklist::Options options;
  options.failures_to_blacklist = 2;
  options.radius_m = 0.5;
  options.duration_s = 60.0;
  FrontierBlacklist blacklist(options);
  const Eigen::Vector2d goal(3.0, 4.0);
  blacklist.ReportFailure(goal, 10.0);
  EXPECT_FALSE(blacklist.IsBlacklisted(goal, 11.0));  // one failure is not enough
  blacklist.ReportFailure(goal + Eigen::Vector2d(0.3, 0.0), 20.0);
  EXPECT_TRUE(blacklist.IsBlacklisted(goal, 21.0));
  EXPECT_TRUE(blacklist.IsBlacklisted(goal + Eigen::Vector2d(0.0, 0.3), 21.0));
  EXPECT_FALSE(blacklist.IsBlacklisted(goal + Eigen::Vector2d(0.0, 2.0), 21.0));  // elsewhere
  EXPECT_TRUE(blacklist.IsBlacklisted(goal, 79.0));
  EXPECT_FALSE(blacklist.IsBlacklisted(goal, 81.0));  // the ban ended 60 s after it began
  blacklist.ReportFailure(goal, 90.0);
  EXPECT_FALSE(blacklist.IsBlacklisted(goal, 91.0));  // old failures do not count again
  blacklist.ReportFailure(goal, 95.0);
  EXPECT_TRUE(blacklist.IsBlacklisted(goal, 96.0));
  blacklist.Clear();  // lifted: the goal is tried again, and needs two new failures
  EXPECT_FALSE(blacklist.IsBlacklisted(goal, 96.0));
  blacklist.ReportFailure(goal, 97.0);
  EXPECT_FALSE(blacklist.IsBlacklisted(goal, 98.0));
}

// A wall seen at a grazing angle has one-cell gaps through which the unknown inside a shelf
// touches the floor: those cells are next to the wall's occupied cells and are no frontier by
// default, while an opening in the wall wider than the reach still is.
TEST(FindFrontiers, LeavesGapsInAWallOutByDefault) {
  GridRaster raster = MakeRaster(40, 50, kUnknown);
  Fill(&raster, 5, 27, 5, 37, kOccupied);
  Fill(&raster, 6, 26, 6, 36, kFree);
  for (int row = 8; row <= 24; row += 2) Fill(&raster, row, row + 1, 36, 37, kUnknown);  // one-cell gaps, right wall
  FrontierOptions options;
  options.min_size_cells = 1;
  EXPECT_TRUE(FindFrontiers(raster, options).empty());
  options.wall_reach_cells = 0;
  EXPECT_FALSE(FindFrontiers(raster, options).empty());
  // A real opening: five cells of the left wall, and the unknown beyond.
  options.wall_reach_cells = 1;
  Fill(&raster, 10, 15, 5, 6, kUnknown);
  const std::vector<Frontier> frontiers = FindFrontiers(raster, options);
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(frontiers[0].cells_m.size(), 3u);  // the opening's ends touch the wall
}

}  // namespace
}  // namespace contextslam::search
