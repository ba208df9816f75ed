#include "mapping/occupancy_grid.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

TEST(OccupancyGridTest, UnwrittenCellsAreUnknown) {
  OccupancyGrid grid;
  EXPECT_EQ(grid.LogOdds({12, -7}), 0.0f);
  EXPECT_DOUBLE_EQ(grid.Probability({12, -7}), 0.5);
  EXPECT_FALSE(grid.IsKnown({12, -7}));
  EXPECT_TRUE(grid.KnownBounds().empty);
  EXPECT_EQ(grid.TileCount(), 0u);
}

TEST(OccupancyGridTest, WorldToCellUsesFloorAndCellCentres) {
  OccupancyGrid grid;  // 0.05 m
  EXPECT_EQ(grid.WorldToCell({0.0, 0.0}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.WorldToCell({0.049, 0.051}), (CellIndex{0, 1}));
  EXPECT_EQ(grid.WorldToCell({-0.001, -0.05}), (CellIndex{-1, -1}));
  EXPECT_NEAR(grid.CellCenter({-1, 2}).x(), -0.025, 1e-12);
  EXPECT_NEAR(grid.CellCenter({-1, 2}).y(), 0.125, 1e-12);
}

TEST(OccupancyGridTest, AddsAndClampsLogOdds) {
  OccupancyGridOptions options;
  options.log_odds_max = 2.0;
  OccupancyGrid grid(options);
  grid.AddLogOdds({3, 4}, 1.5f);
  EXPECT_FLOAT_EQ(grid.LogOdds({3, 4}), 1.5f);
  EXPECT_NEAR(grid.Probability({3, 4}), 1.0 / (1.0 + std::exp(-1.5)), 1e-6);
  grid.AddLogOdds({3, 4}, 1.5f);
  EXPECT_FLOAT_EQ(grid.LogOdds({3, 4}), 2.0f);
}

TEST(OccupancyGridTest, GrowthInEveryDirectionKeepsCoordinates) {
  OccupancyGrid grid;
  const std::vector<CellIndex> cells = {{0, 0}, {500, 3}, {-700, -2}, {5, 900}, {-1, -1000}, {63, 64}};
  float value = 0.5f;
  for (const auto& c : cells) {
    grid.AddLogOdds(c, value);
    value += 0.25f;
  }
  value = 0.5f;
  for (const auto& c : cells) {
    EXPECT_FLOAT_EQ(grid.LogOdds(c), value) << c.x << "," << c.y;
    value += 0.25f;
  }
  const CellBox box = grid.KnownBounds();
  EXPECT_EQ(box.min, (CellIndex{-700, -1000}));
  EXPECT_EQ(box.max, (CellIndex{500, 900}));
  EXPECT_EQ(grid.TileCount(), cells.size());  // each cell in its own tile
}

TEST(OccupancyGridTest, CopyOnWriteLeavesTheOriginalUntouched) {
  OccupancyGrid original;
  original.AddLogOdds({10, 10}, 1.0f);
  original.AddLogOdds({200, 10}, 1.0f);
  OccupancyGrid copy = original;
  EXPECT_TRUE(copy.SharesTileWith(original, {10, 10}));
  EXPECT_TRUE(copy.SharesTileWith(original, {200, 10}));

  copy.AddLogOdds({11, 10}, -2.0f);
  EXPECT_FLOAT_EQ(original.LogOdds({11, 10}), 0.0f);
  EXPECT_FLOAT_EQ(copy.LogOdds({11, 10}), -2.0f);
  EXPECT_FLOAT_EQ(copy.LogOdds({10, 10}), 1.0f);  // the copied tile keeps the old cells
  EXPECT_FALSE(copy.SharesTileWith(original, {10, 10}));
  EXPECT_TRUE(copy.SharesTileWith(original, {200, 10}));  // untouched tile still shared

  // Writing the original after the copy does not leak into the copy either.
  original.AddLogOdds({200, 10}, 3.0f);
  EXPECT_FLOAT_EQ(copy.LogOdds({200, 10}), 1.0f);
  EXPECT_FALSE(copy.SharesTileWith(original, {200, 10}));
}

TEST(OccupancyGridTest, CopyThenGrowKeepsSharedTiles) {
  OccupancyGrid original;
  original.AddLogOdds({0, 0}, 1.0f);
  OccupancyGrid copy = original;
  copy.AddLogOdds({-5000, 4000}, 1.0f);  // forces the tile window to be rebuilt
  EXPECT_TRUE(copy.SharesTileWith(original, {0, 0}));
  EXPECT_FLOAT_EQ(copy.LogOdds({0, 0}), 1.0f);
  EXPECT_FLOAT_EQ(original.LogOdds({-5000, 4000}), 0.0f);
}

// The tile cursor of the ray-tracing writer: the same cells and values as plain AddLogOdds, across
// tile borders, with growth in between, clamped, and with copy on write of shared tiles.
TEST(OccupancyGridTest, TileCursorWritesWhatAddLogOddsWrites) {
  OccupancyGridOptions options;
  options.log_odds_min = -1.0;
  OccupancyGrid original(options);
  original.AddLogOdds({62, 5}, 0.5f);
  original.AddLogOdds({-70, 5}, 0.5f);
  OccupancyGrid plain = original;
  OccupancyGrid cursor = original;
  OccupancyGrid::WriteCursor write_cursor;
  // A run from x = 60 to 67 crosses the tile border at 64, then a jump far left grows the grid.
  std::vector<CellIndex> cells;
  for (int x = 60; x < 68; ++x) cells.push_back({x, 5});
  cells.push_back({-70, 5});
  cells.push_back({-70, 5});
  for (int i = 0; i < 3; ++i) cells.push_back({-71, 5});
  cells.push_back({62, 5});
  for (const CellIndex& c : cells) {
    plain.AddLogOdds(c, -0.4f);
    cursor.AddLogOdds(c, -0.4f, &write_cursor);
  }
  for (int x = -80; x < 80; ++x) EXPECT_FLOAT_EQ(cursor.LogOdds({x, 5}), plain.LogOdds({x, 5})) << x;
  EXPECT_FLOAT_EQ(cursor.LogOdds({-70, 5}), -0.3f);  // 0.5 − 2 · 0.4
  EXPECT_FLOAT_EQ(cursor.LogOdds({62, 5}), -0.3f);
  EXPECT_FLOAT_EQ(cursor.LogOdds({60, 5}), -0.4f);
  EXPECT_FLOAT_EQ(cursor.LogOdds({-71, 5}), -1.0f);  // clamped at log_odds_min
  // The grid they were copied from saw none of it.
  EXPECT_FLOAT_EQ(original.LogOdds({62, 5}), 0.5f);
  EXPECT_FLOAT_EQ(original.LogOdds({60, 5}), 0.0f);
  EXPECT_FALSE(cursor.SharesTileWith(original, {62, 5}));
}

// The hit bit the grid keeps for 'cell' (false for a tile never written).
bool HitBit(const OccupancyGrid& grid, const CellIndex& cell) {
  const OccupancyGrid::Tile* tile = grid.FindTile(OccupancyGrid::TileOf(cell.x), OccupancyGrid::TileOf(cell.y));
  if (tile == nullptr) return false;
  return (tile->hit_and_positive_rows[OccupancyGrid::OffsetInTile(cell.y)] >> OccupancyGrid::OffsetInTile(cell.x)) & 1u;
}

TEST(OccupancyGridTest, HitBitsFollowHitsAndLogOddsThroughCopies) {
  OccupancyGrid grid;  // 0.05 m cells: a 10 × 10 m square spans several tiles of 3.2 m
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  std::uniform_int_distribution<int> kind(0, 3);
  std::vector<OccupancyGrid> copies;
  int positive_without_hit = 0, hit_but_not_positive = 0, set = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p(coordinate(rng), coordinate(rng));
    switch (kind(rng)) {
      case 0:
        grid.AddHit(p);
        break;
      case 1:
        grid.AddLogOdds(grid.WorldToCell(p), 1.5f);
        break;  // positive, but not a hit
      default:
        grid.AddLogOdds(grid.WorldToCell(p), -0.9f);
        break;
    }
    if (i % 5000 == 0) copies.push_back(grid);  // later writes copy the shared tiles
  }
  for (int y = -110; y < 110; ++y) {
    for (int x = -110; x < 110; ++x) {
      const GridCell& cell = grid.Cell({x, y});
      ASSERT_EQ(HitBit(grid, {x, y}), OccupancyGrid::IsHitAndPositive(cell)) << x << " " << y;
      positive_without_hit += cell.hits == 0 && cell.log_odds > 0.0f;
      hit_but_not_positive += cell.hits > 0 && cell.log_odds <= 0.0f;
      set += HitBit(grid, {x, y});
      for (const OccupancyGrid& copy : copies) {
        ASSERT_EQ(HitBit(copy, {x, y}), OccupancyGrid::IsHitAndPositive(copy.Cell({x, y}))) << x << " " << y;
      }
    }
  }
  // Every case came up.
  EXPECT_GT(positive_without_hit, 100);
  EXPECT_GT(hit_but_not_positive, 100);
  EXPECT_GT(set, 100);
}

TEST(OccupancyGridTest, HitBitsFromAnyColumnJoinTheTilesOfTheRow) {
  OccupancyGrid grid;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> coordinate(-6.0, 6.0);  // 0.05 m cells: tiles -2 … 1
  for (int i = 0; i < 3000; ++i) grid.AddHit({coordinate(rng), coordinate(rng)});
  int set = 0;
  for (int y = -130; y < 130; y += 7) {
    for (int x0 = -200; x0 < 140; ++x0) {  // every offset in a tile, and past the grid's edges
      std::uint64_t expected = 0;
      for (int i = 0; i < 64; ++i) {
        if (OccupancyGrid::IsHitAndPositive(grid.Cell({x0 + i, y}))) expected |= std::uint64_t{1} << i;
      }
      ASSERT_EQ(grid.HitBitsFrom(x0, y), expected) << x0 << " " << y;
      set += expected != 0;
    }
  }
  EXPECT_GT(set, 1000);
}

}  // namespace
}  // namespace contextslam::mapping
