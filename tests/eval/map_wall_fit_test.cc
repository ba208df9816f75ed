#include "eval/map_wall_fit.h"

#include <gtest/gtest.h>

#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

World TinyWorld() {
  World world;
  world.walls = testing::TinyWalls();
  world.robot.start = frontend::Pose2(1.0, 1.0, 0.0);
  return world;
}

// The tiny world's walls drawn as an occupied map, plus five occupied cells in the open at
// x = 2.5 .. 2.7 m, y = 3 m (a person painted into the map), 1 m or more from any wall.
frontend::GreyImage WallsAndAPerson(std::size_t* wall_cells) {
  frontend::GreyImage map;
  map.width = testing::kTinyWidth;
  map.height = testing::kTinyHeight;
  map.pixels.assign(static_cast<std::size_t>(map.width) * map.height, 254);
  *wall_cells = 0;
  for (int iy = 0; iy < map.height; ++iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      const bool person = iy == 60 && ix >= 50 && ix < 55;
      if (testing::TinyIsWall(ix, iy) || person) map.pixels[(map.height - 1 - iy) * map.width + ix] = 0;
      if (testing::TinyIsWall(ix, iy)) ++*wall_cells;
    }
  }
  return map;
}

TEST(MapWallFitTest, CountsTheCellsOffTheWalls) {
  std::size_t walls = 0;
  const frontend::GreyImage map = WallsAndAPerson(&walls);
  const MapWallFit fit = FitMapToWalls(map, 0.05, Eigen::Vector2d::Zero(), TinyWorld(), 0.1);
  EXPECT_EQ(fit.occupied, walls + 5);
  EXPECT_EQ(fit.off_walls, 5u);
  EXPECT_NEAR(fit.OffWallShare(), 5.0 / (walls + 5), 1e-12);
  EXPECT_NEAR(fit.alignment.x_m, 0.0, 1e-9);
}

TEST(MapWallFitTest, AMapOffsetAsAWholeDoesNotCount) {
  std::size_t walls = 0;
  const frontend::GreyImage map = WallsAndAPerson(&walls);
  // The same map 0.3 m to the right of where it belongs.
  const MapWallFit fit = FitMapToWalls(map, 0.05, Eigen::Vector2d(0.3, 0.0), TinyWorld(), 0.1);
  EXPECT_EQ(fit.off_walls, 5u);
  EXPECT_NEAR(fit.alignment.x_m, -0.3, 0.051);
  // Without the tolerance's slack the border cells' edges still count: a tighter tolerance
  // never finds fewer cells off the walls.
  EXPECT_GE(FitMapToWalls(map, 0.05, Eigen::Vector2d::Zero(), TinyWorld(), 0.01).off_walls, 5u);
}

}  // namespace
}  // namespace contextslam::eval
