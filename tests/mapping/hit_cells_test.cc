// A grid kept as its hit cells and the cells it saw: the same to the scan matcher, in a fraction
// of the memory.
#include "mapping/hit_cells.h"

#include <random>

#include <gtest/gtest.h>

#include "mapping/scan_matcher.h"
#include "tests/testing/synthetic_room.h"

namespace contextslam::mapping {
namespace {

// The scan matcher scores and matches on 'whole' exactly as on 'room', from starts around a pose.
void ExpectTheSameMatches(const OccupancyGrid& room, const OccupancyGrid& whole) {
  const ScanMatcher matcher{ScanMatcherOptions()};
  const frontend::Pose2 truth(2.8, 1.8, 0.2);
  const PreparedScan scan = PrepareScan(testing::SyntheticScan(truth, 0.01, 7), matcher.options());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  for (int i = 0; i < 20; ++i) {
    const frontend::Pose2 start(truth.x_m + offset(rng), truth.y_m + offset(rng), truth.theta_rad + offset(rng) / 3);
    ASSERT_EQ(matcher.Score(room, start, scan), matcher.Score(whole, start, scan)) << "start " << i;
    const ScanMatch a = matcher.Match(room, start, scan), b = matcher.Match(whole, start, scan);
    ASSERT_EQ(a.ok, b.ok);
    ASSERT_EQ(a.pose.x_m, b.pose.x_m);
    ASSERT_EQ(a.pose.y_m, b.pose.y_m);
    ASSERT_EQ(a.pose.theta_rad, b.pose.theta_rad);
  }
}

TEST(HitCellsTest, TheGridMadeWholeAgainHoldsEveryHitCellAsItWasAndTheOtherSeenCellsAsFree) {
  const OccupancyGrid room = testing::RoomMap();
  const HitCells hits(room);
  const OccupancyGrid whole = hits.ToGrid();
  const CellBox box = room.KnownBounds();
  std::size_t hit_cells = 0, free_cells = 0;
  for (int y = box.min.y; y <= box.max.y; ++y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      const GridCell& a = room.Cell({x, y});
      const GridCell& b = whole.Cell({x, y});
      if (a.hits > 0) {
        ++hit_cells;
        ASSERT_EQ(a.log_odds, b.log_odds) << x << " " << y;
        ASSERT_EQ(a.hits, b.hits);
        ASSERT_EQ(a.hit_dx, b.hit_dx);
        ASSERT_EQ(a.hit_dy, b.hit_dy);
      } else if (room.IsKnown({x, y})) {
        ++free_cells;
        ASSERT_LT(a.log_odds, 0.0f) << x << " " << y;  // no beam ended here: only ever taken off
        ASSERT_EQ(b.log_odds, HitCells::kSeenFreeLogOdds) << x << " " << y;
        ASSERT_EQ(b.hits, 0);
      } else {
        ASSERT_FALSE(whole.IsKnown({x, y})) << x << " " << y;
      }
    }
  }
  EXPECT_EQ(hits.size(), hit_cells);
  EXPECT_GT(free_cells, 10 * hit_cells);  // a room: far more free space than wall
}

TEST(HitCellsTest, TheScanMatcherScoresAndMatchesOnItAsOnTheGrid) {
  const OccupancyGrid room = testing::RoomMap();
  const HitCells cells(room);
  ExpectTheSameMatches(room, cells.ToGrid());
  ExpectTheSameMatches(room, cells.HitGrid());
}

TEST(HitCellsTest, TheHitGridHoldsTheHitCellsAlone) {
  const OccupancyGrid room = testing::RoomMap();
  const OccupancyGrid hits = HitCells(room).HitGrid();
  const CellBox box = room.KnownBounds();
  for (int y = box.min.y; y <= box.max.y; ++y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      const GridCell& a = room.Cell({x, y});
      if (a.hits > 0) {
        ASSERT_EQ(hits.Cell({x, y}).log_odds, a.log_odds) << x << " " << y;
      } else {
        ASSERT_FALSE(hits.IsKnown({x, y})) << x << " " << y;
      }
    }
  }
}

}  // namespace
}  // namespace contextslam::mapping
