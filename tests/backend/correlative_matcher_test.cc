#include "backend/correlative_matcher.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "backend/likelihood_field.h"
#include "tests/backend/wall_scene.h"

namespace contextslam::backend {
namespace {

using test::MakeScene;
using test::PointsFrom;
using test::Scene;

TEST(CorrelativeMatcherTest, FindsTheTruePoseFromAnOffsetStart) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const frontend::Pose2 truth(1.2, 1.0, 0.3);
  const frontend::Pose2 start(1.2 + 0.2, 1.0 - 0.15, 0.3 + 0.07);  // inside the ±0.3 m, ±0.1 rad window
  const CorrelativeMatch match = SearchCorrelative(field, PointsFrom(scene, truth), start, {});
  ASSERT_TRUE(match.ok);
  // The lattice is 0.05 m and 0.01 rad: the best candidate is the lattice point nearest the truth.
  EXPECT_NEAR(match.pose.x_m, truth.x_m, 0.026);
  EXPECT_NEAR(match.pose.y_m, truth.y_m, 0.026);
  EXPECT_NEAR(match.pose.theta_rad, truth.theta_rad, 0.0051);
  EXPECT_GT(match.score, 0.8);
}

TEST(CorrelativeMatcherTest, APoseOutsideTheWindowIsNotFound) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const frontend::Pose2 truth(1.2, 1.0, 0.3);
  const CorrelativeMatch match = SearchCorrelative(field, PointsFrom(scene, truth), {1.2, 1.0, 0.6}, {});
  ASSERT_TRUE(match.ok);
  EXPECT_LT(match.score, 0.6);  // below the default acceptance of a scan closure
}

TEST(CorrelativeMatcherTest, PointsInUnknownSpaceGiveNoMatch) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const std::vector<Eigen::Vector2d> far_away(50, Eigen::Vector2d(100.0, 100.0));
  EXPECT_FALSE(SearchCorrelative(field, far_away, {}, {}).ok);
  EXPECT_LT(field.At({100.0, 100.0}), 0.0f);
  EXPECT_FLOAT_EQ(field.At({1.0, 0.01}), 1.0f);  // on the wall
}

// The search written plainly: every candidate pose, every point looked up on its own.
CorrelativeMatch PlainSearch(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                             const frontend::Pose2& initial, const CorrelativeSearchOptions& options) {
  CorrelativeMatch best;
  const double step = field.resolution();  // the options' 0.05 m is one cell
  for (int a = -10; a <= 10; ++a) {
    for (int iy = -6; iy <= 6; ++iy) {
      for (int ix = -6; ix <= 6; ++ix) {
        const frontend::Pose2 pose(initial.x_m + ix * step, initial.y_m + iy * step,
                                   initial.theta_rad + a * options.angular_step_rad);
        double sum = 0.0;
        std::size_t known = 0;
        for (const Eigen::Vector2d& p : points) {
          // The cell of the point rotated about the start, then shifted by whole cells.
          const Eigen::Vector2i cell =
              field.CellOf(Eigen::Rotation2Dd(pose.theta_rad) * p + Eigen::Vector2d(initial.x_m, initial.y_m));
          const float value = field.ValueOfCell(cell.x() + ix, cell.y() + iy);
          if (value < 0.0f) continue;
          sum += value;
          ++known;
        }
        if (known < (points.size() + 1) / 2) continue;
        const double score = sum / static_cast<double>(known);
        if (!best.ok || score > best.score) best = {pose, score, true};
      }
    }
  }
  return best;
}

TEST(CorrelativeMatcherTest, ScoresEveryCandidateAsAPlainSearchDoesToTheBit) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const frontend::Pose2 truth(1.2, 1.0, 0.3);
  const std::vector<Eigen::Vector2d> points = PointsFrom(scene, truth);
  // Starts near the middle, and near the field's edge, where some points' candidates fall
  // outside it or in unknown cells.
  for (const frontend::Pose2& start :
       {frontend::Pose2(1.4, 0.85, 0.37), frontend::Pose2(1.0, 1.2, 0.25), frontend::Pose2(0.95, 0.8, 0.3)}) {
    const CorrelativeMatch fast = SearchCorrelative(field, points, start, {});
    const CorrelativeMatch plain = PlainSearch(field, points, start, {});
    ASSERT_TRUE(plain.ok);
    EXPECT_EQ(fast.ok, plain.ok);
    EXPECT_EQ(fast.score, plain.score);
    EXPECT_EQ(fast.pose.x_m, plain.pose.x_m);
    EXPECT_EQ(fast.pose.y_m, plain.pose.y_m);
    EXPECT_EQ(fast.pose.theta_rad, plain.pose.theta_rad);
  }
}

TEST(LikelihoodFieldTest, APooledCellHoldsTheLargestValueOfItsBlock) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const LikelihoodField pooled = field.MaxPooled(4);
  // Three more cells below in x and y: pooled cell (x, y) is field cell (x - 3, y - 3).
  ASSERT_EQ(pooled.width(), field.width() + 3);
  ASSERT_EQ(pooled.height(), field.height() + 3);
  int unknown_blocks = 0;
  for (int y = 0; y < pooled.height(); ++y) {
    for (int x = 0; x < pooled.width(); ++x) {
      float largest = -1.0f;  // ValueOfCell is -1 for unknown cells and beyond the field
      for (int dy = 0; dy < 4; ++dy) {
        for (int dx = 0; dx < 4; ++dx) largest = std::max(largest, field.ValueOfCell(x - 3 + dx, y - 3 + dy));
      }
      ASSERT_EQ(pooled.ValueOfCell(x, y), largest) << "cell " << x << ", " << y;
      unknown_blocks += largest < 0.0f;
    }
  }
  EXPECT_GT(unknown_blocks, 0);  // the scene's outside is unknown: the case is exercised
  // The same world point: the lowest corner of the field is known in both.
  const Eigen::Vector2d corner(0.01, 0.01);
  EXPECT_GE(pooled.At(corner), field.At(corner));
  EXPECT_GE(pooled.At(corner - Eigen::Vector2d(0.1, 0.1)), 0.0f);  // below the field, its block reaches in
  EXPECT_EQ(field.MaxPooled(1).ValueOfCell(10, 10), field.ValueOfCell(10, 10));
}

TEST(CorrelativeMatcherTest, TheBestCandidatesComeBestFirstAndStartWithTheSearchsOwn) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const std::vector<Eigen::Vector2d> points = PointsFrom(scene, {1.2, 1.0, 0.3});
  const frontend::Pose2 start(1.4, 0.85, 0.37);
  const CorrelativeMatch best = SearchCorrelative(field, points, start, {});
  const std::vector<CorrelativeMatch> top = SearchCorrelativeBest(field, points, start, {}, 5);
  ASSERT_EQ(top.size(), 5u);
  EXPECT_EQ(top[0].score, best.score);
  EXPECT_EQ(top[0].pose.x_m, best.pose.x_m);
  EXPECT_EQ(top[0].pose.y_m, best.pose.y_m);
  EXPECT_EQ(top[0].pose.theta_rad, best.pose.theta_rad);
  for (std::size_t i = 1; i < top.size(); ++i) EXPECT_LE(top[i].score, top[i - 1].score);
  EXPECT_TRUE(SearchCorrelativeBest(field, points, start, {}, 0).empty());
}

TEST(CorrelativeMatcherTest, AWideSearchFindsAPoseFarOutsideTheWindowAsAnExhaustiveOneDoes) {
  const Scene scene = MakeScene();
  const LikelihoodField field(scene.grid, 0.0, 0.05);
  const frontend::Pose2 truth(1.2, 1.0, 0.3);
  const std::vector<Eigen::Vector2d> points = PointsFrom(scene, truth);
  const frontend::Pose2 start(1.2 + 0.6, 1.0 - 0.45, 0.3 + 0.12);  // outside ±0.3 m, ±0.1 rad
  EXPECT_LT(SearchCorrelative(field, points, start, {}).score, 0.6);
  CorrelativeSearchOptions wide;
  wide.window_m = 1.0;
  wide.window_rad = 0.15;
  const CorrelativeMatch exhaustive = SearchCorrelative(field, points, start, wide);
  const CorrelativeMatch found = SearchWide(field, field.MaxPooled(4), 4, points, start, wide, 256);
  ASSERT_TRUE(found.ok);
  EXPECT_NEAR(found.pose.x_m, truth.x_m, 0.026);
  EXPECT_NEAR(found.pose.y_m, truth.y_m, 0.026);
  EXPECT_NEAR(found.pose.theta_rad, truth.theta_rad, 0.0051);
  // The two lattices share their points (blocks of 4 cells from the start, fine steps of one),
  // so the wide search's best is the exhaustive search's, score and all.
  EXPECT_EQ(found.score, exhaustive.score);
  EXPECT_NEAR(found.pose.x_m, exhaustive.pose.x_m, 1e-9);
  EXPECT_NEAR(found.pose.y_m, exhaustive.pose.y_m, 1e-9);
}

}  // namespace
}  // namespace contextslam::backend
