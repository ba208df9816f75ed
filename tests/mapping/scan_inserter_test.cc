#include "mapping/scan_inserter.h"

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

using frontend::LaserScan;
using frontend::Pose2;

// One beam straight ahead of the laser.
LaserScan SingleBeam(float range_m, double max_range_m = 10.0) {
  LaserScan scan;
  scan.ranges_m = {range_m};
  scan.range_max_m = max_range_m;
  return scan;
}

TEST(TraceLineTest, VisitsEveryCellOfAnAxisAlignedAndADiagonalLine) {
  std::vector<CellIndex> cells;
  TraceLine({0, 0}, {3, 0}, [&](const CellIndex& c) { cells.push_back(c); });
  EXPECT_EQ(cells, (std::vector<CellIndex>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  cells.clear();
  TraceLine({2, 2}, {-1, -1}, [&](const CellIndex& c) { cells.push_back(c); });
  EXPECT_EQ(cells, (std::vector<CellIndex>{{2, 2}, {1, 1}, {0, 0}, {-1, -1}}));
  cells.clear();
  TraceLine({0, 0}, {0, 0}, [&](const CellIndex& c) { cells.push_back(c); });
  EXPECT_EQ(cells.size(), 1u);
}

TEST(TraceLineTest, SteepLineIsConnected) {
  std::vector<CellIndex> cells;
  TraceLine({0, 0}, {2, 7}, [&](const CellIndex& c) { cells.push_back(c); });
  ASSERT_EQ(cells.size(), 8u);  // one cell per row of the major axis
  for (std::size_t i = 1; i < cells.size(); ++i) {
    EXPECT_EQ(cells[i].y - cells[i - 1].y, 1);
    EXPECT_LE(std::abs(cells[i].x - cells[i - 1].x), 1);
  }
}

TEST(ScanInserterTest, BeamMarksFreeCellsAndItsEndOccupied) {
  OccupancyGrid grid;  // 0.05 m cells
  // Robot at (0.025, 0.025) facing +x: the beam runs along row 0 and ends 1 m ahead, in cell 20.
  InsertScan(Pose2(0.025, 0.025, 0.0), SingleBeam(1.0f), {}, &grid);
  for (int x = 0; x < 20; ++x) EXPECT_LT(grid.LogOdds({x, 0}), 0.0f) << x;
  EXPECT_GT(grid.LogOdds({20, 0}), 0.0f);
  EXPECT_EQ(grid.LogOdds({21, 0}), 0.0f);
  EXPECT_EQ(grid.LogOdds({10, 1}), 0.0f);
}

TEST(ScanInserterTest, LaserOffsetAndHeadingPlaceTheBeam) {
  OccupancyGrid grid;
  LaserScan scan = SingleBeam(0.5f);
  scan.laser_offset = Pose2(0.5, 0.0, 0.0);  // laser 0.5 m ahead of the robot's origin
  // Robot facing +y: the laser is at (0.025, 0.525) and the beam ends at y = 1.025.
  InsertScan(Pose2(0.025, 0.025, M_PI / 2.0), scan, {}, &grid);
  EXPECT_GT(grid.LogOdds({0, 20}), 0.0f);
  EXPECT_LT(grid.LogOdds({0, 15}), 0.0f);
  EXPECT_EQ(grid.LogOdds({0, 5}), 0.0f);  // behind the laser: untouched
}

TEST(ScanInserterTest, NoReturnClearsUpToTheLimitAndMarksNoObstacle) {
  OccupancyGrid grid;
  ScanInsertionOptions options;
  options.no_return_clear_range_m = 2.0;
  InsertScan(Pose2(0.025, 0.025, 0.0), SingleBeam(81.83f, 40.0), options, &grid);
  for (int x = 0; x <= 40; ++x) EXPECT_LT(grid.LogOdds({x, 0}), 0.0f) << x;
  EXPECT_EQ(grid.LogOdds({41, 0}), 0.0f);
  const CellBox box = grid.KnownBounds();
  EXPECT_EQ(box.max.x, 40);
}

TEST(ScanInserterTest, HitBeyondTheUsableRangeOnlyClears) {
  OccupancyGrid grid;
  ScanInsertionOptions options;
  options.max_usable_range_m = 1.0;
  InsertScan(Pose2(0.025, 0.025, 0.0), SingleBeam(3.0f), options, &grid);
  EXPECT_LT(grid.LogOdds({20, 0}), 0.0f);
  EXPECT_EQ(grid.LogOdds({60, 0}), 0.0f);
}

TEST(ScanInserterTest, SkipsInvalidAndDynamicBeams) {
  OccupancyGrid grid;
  LaserScan scan = SingleBeam(0.01f);
  scan.range_min_m = 0.05;
  InsertScan(Pose2(), scan, {}, &grid);
  EXPECT_EQ(grid.TileCount(), 0u);
  LaserScan person = SingleBeam(1.0f);
  person.static_weights = {0.1f};  // the beam hit a moving person
  InsertScan(Pose2(), person, {}, &grid);
  EXPECT_EQ(grid.TileCount(), 0u);
}

}  // namespace
}  // namespace contextslam::mapping
