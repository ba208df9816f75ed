#include "search/travel_distance.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/search/room_raster.h"

namespace contextslam::search {
namespace {

// A one-cell corridor bent around a block of wall, for a robot small enough to use every free
// cell: the travel distance must follow the corridor, not the straight line through the block.
class TravelDistanceFieldTest : public ::testing::Test {
 protected:
  TravelDistanceFieldTest() {
    raster_.resolution_m = 0.05;
    raster_.origin = {0, 0};
    raster_.state = cv::Mat1b(30, 30, static_cast<std::uint8_t>(kOccupied));
    testing::Fill(&raster_, 5, 5, 1, 21, kFree);   // row 5, columns 5..25
    testing::Fill(&raster_, 5, 25, 21, 1, kFree);  // column 25, rows 5..25
    testing::Fill(&raster_, 20, 10, 2, 2, kFree);  // a pocket no corridor reaches
    options_.robot_radius_m = 0.01;
    options_.safety_margin_m = 0.0;
  }

  GridRaster raster_;
  TraversabilityOptions options_;
};

TEST_F(TravelDistanceFieldTest, DistanceFollowsTheCorridorAroundTheBlock) {
  const TraversabilityMap map(raster_, options_);
  const Eigen::Vector2d start = raster_.Center(5, 5), goal = raster_.Center(25, 25);
  const TravelDistanceField field(map, start);
  EXPECT_EQ(field.DistanceM(start), 0.0);
  // 20 cells along row 5 and 20 up column 25; the corner may be cut by one diagonal step.
  const double corridor_m = 40 * 0.05;
  EXPECT_NEAR(field.DistanceM(goal), corridor_m, 0.05);
  EXPECT_LE(field.DistanceM(goal), corridor_m + 1e-6);
  EXPECT_GT(field.DistanceM(goal), (goal - start).norm() + 0.5);
}

TEST_F(TravelDistanceFieldTest, PathDescendsFromGoalToStart) {
  const TraversabilityMap map(raster_, options_);
  const Eigen::Vector2d start = raster_.Center(5, 5), goal = raster_.Center(25, 25);
  const TravelDistanceField field(map, start);
  const std::vector<Eigen::Vector2d> path = field.PathTo(goal);
  ASSERT_GE(path.size(), 2u);
  EXPECT_TRUE(path.front().isApprox(start));
  EXPECT_TRUE(path.back().isApprox(goal));
  double length_m = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double step = (path[i] - path[i - 1]).norm();
    EXPECT_LE(step, 0.05 * std::sqrt(2.0) + 1e-9);  // neighbouring cells
    EXPECT_TRUE(map.IsTraversable(path[i]));
    length_m += step;
  }
  EXPECT_NEAR(length_m, field.DistanceM(goal), 1e-4);
}

TEST_F(TravelDistanceFieldTest, UnreachableCellsAreInfinitelyFar) {
  const TraversabilityMap map(raster_, options_);
  const TravelDistanceField field(map, raster_.Center(5, 5));
  const Eigen::Vector2d pocket = raster_.Center(20, 10);
  EXPECT_TRUE(map.IsTraversable(pocket));
  EXPECT_TRUE(std::isinf(field.DistanceM(pocket)));
  EXPECT_TRUE(field.PathTo(pocket).empty());
  EXPECT_TRUE(std::isinf(field.DistanceM({-1.0, -1.0})));
}

}  // namespace
}  // namespace contextslam::search
