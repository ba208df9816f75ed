// The likelihood field stored by tiles: its values against a brute-force distance to the walls,
// unknown cells, and the memory of a large map that is mostly never seen.
#include "backend/likelihood_field.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mapping/hit_cells.h"
#include "tests/backend/wall_scene.h"

namespace contextslam::backend {
namespace {

// exp(−d² / 2σ²), d the distance from cell 'c' to the nearest cell of 'grid' above 0, by looking
// at every cell of 'box'.
double BruteForceValue(const mapping::OccupancyGrid& grid, const mapping::CellBox& box, const mapping::CellIndex& c,
                       double sigma_m) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int y = box.min.y; y <= box.max.y; ++y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      if (grid.LogOdds({x, y}) > 0.0f) nearest = std::min(nearest, std::hypot(x - c.x, y - c.y));
    }
  }
  const double d = nearest * grid.resolution();
  return std::exp(-d * d / (2.0 * sigma_m * sigma_m));
}

void ExpectBruteForceValues(double sigma_m, LikelihoodField::Unknown unknown) {
  const test::Scene scene = test::MakeScene();  // 4 × 3 m: two tiles wide, so windows cross tile borders
  const LikelihoodField field(scene.grid, 0.0, sigma_m, unknown);
  const mapping::CellBox box = scene.grid.KnownBounds();
  ASSERT_EQ(field.width(), box.Width());
  ASSERT_EQ(field.height(), box.Height());
  for (int y = 0; y < field.height(); y += 3) {
    for (int x = 0; x < field.width(); x += 2) {
      const mapping::CellIndex cell{box.min.x + x, box.min.y + y};
      const float value = field.ValueOfCell(x, y);
      const auto expected = static_cast<float>(BruteForceValue(scene.grid, box, cell, sigma_m));
      if (scene.grid.IsKnown(cell)) {
        // OpenCV's distances are floats: a relative error of 1e-7 in d is one of 2 d²/σ² · 1e-7
        // in the value, below 1e-4 out to where it vanishes.
        ASSERT_NEAR(value, expected, 1e-4 * expected) << "cell " << x << ", " << y;
      } else if (unknown == LikelihoodField::Unknown::kUnknownKeepsValue) {
        ASSERT_LT(value, 0.0f);
        // Held as −1 − v: to a float's precision between 1 and 2, 1.2e-7.
        ASSERT_NEAR(LikelihoodField::UnknownValue(value), expected, 1e-4 * expected + 1.2e-7)
            << "cell " << x << ", " << y;
      } else {
        ASSERT_EQ(value, -1.0f) << "cell " << x << ", " << y;
      }
    }
  }
}

TEST(LikelihoodFieldTest, EveryCellHoldsTheKernelOfItsDistanceToTheNearestWall) {
  // σ = 1 cell: the distances matter out to 15 cells; σ = 4 cells: out to a whole tile.
  ExpectBruteForceValues(0.05, LikelihoodField::Unknown::kUnknownIsMinusOne);
  ExpectBruteForceValues(0.2, LikelihoodField::Unknown::kUnknownIsMinusOne);
}

TEST(LikelihoodFieldTest, UnknownCellsKeepTheirValueBehindTheSignWhenAsked) {
  ExpectBruteForceValues(0.05, LikelihoodField::Unknown::kUnknownKeepsValue);
  ExpectBruteForceValues(0.2, LikelihoodField::Unknown::kUnknownKeepsValue);
  EXPECT_EQ(LikelihoodField::UnknownValue(-1.0f), 0.0f);
  EXPECT_EQ(LikelihoodField::UnknownValue(0.25f), 0.25f);
}

TEST(LikelihoodFieldTest, ARowSpanIsTheRowsCellsWithinOneTile) {
  const test::Scene scene = test::MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  int spans = 0;
  for (int y = 0; y < field.height(); ++y) {
    for (int x0 = 0; x0 + 4 < field.width(); ++x0) {
      const float* span = field.RowSpan(x0, x0 + 4, y);
      if (span == nullptr) continue;  // crosses a tile border
      ++spans;
      for (int i = 0; i <= 4; ++i) ASSERT_EQ(span[i], field.ValueOfCell(x0 + i, y));
    }
  }
  EXPECT_GT(spans, field.height() * (field.width() - 12));  // only runs across a border are left out
  EXPECT_EQ(field.RowSpan(-1, 3, 0), nullptr);
  EXPECT_EQ(field.RowSpan(0, field.width(), 0), nullptr);
}

TEST(LikelihoodFieldTest, TheFieldOfAGridKeptAsItsHitAndSeenCellsIsTheFieldOfTheGrid) {
  const test::Scene scene = test::MakeScene();
  const mapping::OccupancyGrid kept = mapping::HitCells(scene.grid).ToGrid();
  for (const double threshold : {0.0, 1.0}) {
    const LikelihoodField whole(scene.grid, threshold, 0.05), from_cells(kept, threshold, 0.05);
    ASSERT_EQ(from_cells.width(), whole.width());
    ASSERT_EQ(from_cells.height(), whole.height());
    int known = 0;
    for (int y = -2; y < whole.height() + 2; ++y) {
      for (int x = -2; x < whole.width() + 2; ++x) {
        ASSERT_EQ(from_cells.ValueOfCell(x, y), whole.ValueOfCell(x, y)) << "cell " << x << ", " << y;
        known += whole.ValueOfCell(x, y) >= 0.0f;
      }
    }
    EXPECT_GT(known, whole.width() * whole.height() / 2);  // the scene is mostly seen
  }
}

TEST(LikelihoodFieldTest, MemoryOfASparseLargeMapGrowsWithTheAreaSeenNotItsBoundingBox) {
  // Two 2 × 2 m rooms 300 m apart diagonally: a 6000 × 6000-cell bounding box (144 MB as one
  // array of floats), of which a few tiles were ever seen.
  mapping::OccupancyGrid grid;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(300.0, 300.0)}) {
    for (double x = 0.0; x <= 2.0; x += 0.025) {
      for (double y = 0.0; y <= 2.0; y += 0.025) {
        const bool wall = x < 0.05 || y < 0.05 || x > 1.95 || y > 1.95;
        grid.AddLogOdds(grid.WorldToCell(corner + Eigen::Vector2d(x, y)), wall ? 2.0f : -1.0f);
      }
    }
  }
  const LikelihoodField field(grid, 0.0, 0.05, LikelihoodField::Unknown::kUnknownKeepsValue);
  EXPECT_GE(field.width(), 6000);
  EXPECT_GE(field.height(), 6000);
  // Each room lies in at most 2 × 2 tiles, and the tiles around them hold the values behind
  // their walls: at most 4 × 4 tiles a room, 64 KB each.
  EXPECT_LE(field.TileCount(), 32u);
  EXPECT_FLOAT_EQ(field.At({0.01, 1.0}), 1.0f);      // on a wall of the first room
  EXPECT_FLOAT_EQ(field.At({301.99, 301.0}), 1.0f);  // and of the second
  EXPECT_LT(field.At({150.0, 150.0}), 0.0f);         // between them: never seen
  EXPECT_EQ(LikelihoodField::UnknownValue(field.At({150.0, 150.0})), 0.0f);
  const LikelihoodField pooled = field.MaxPooled(4);
  EXPECT_LE(pooled.TileCount(), 2 * field.TileCount());
  EXPECT_FLOAT_EQ(pooled.At({0.0, 1.0}), 1.0f);
}

}  // namespace
}  // namespace contextslam::backend
