#include "backend/branch_and_bound_matcher.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "backend/likelihood_field.h"
#include "mapping/occupancy_grid.h"

namespace contextslam::backend {
namespace {

// A 40 × 30 m floor: outer walls, and walls and boxes placed at random (fixed seed), so that
// no two places look alike. Walls are drawn as occupied cells, the floor between as free.
struct Floor {
  mapping::OccupancyGrid grid;
  std::vector<Eigen::Vector2d> wall_points;  // every 0.02 m
};

Floor MakeFloor() {
  Floor f;
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.02));
    for (int i = 0; i <= n; ++i) f.wall_points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  wall({0, 0}, {40, 0});
  wall({40, 0}, {40, 30});
  wall({40, 30}, {0, 30});
  wall({0, 30}, {0, 0});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(2.0, 38.0), y(2.0, 28.0), length(1.0, 6.0), side(0.3, 1.5);
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector2d a(x(random), y(random));
    if (i % 2 == 0) {
      wall(a, a + Eigen::Vector2d(length(random), 0.0));
    } else {
      wall(a, a + Eigen::Vector2d(0.0, length(random)));
    }
    const Eigen::Vector2d b(x(random), y(random));
    const double s = side(random);
    wall(b, b + Eigen::Vector2d(s, 0));
    wall(b + Eigen::Vector2d(s, 0), b + Eigen::Vector2d(s, s));
  }
  for (double px = 0.025; px < 40.0; px += 0.05) {
    for (double py = 0.025; py < 30.0; py += 0.05) f.grid.AddLogOdds(f.grid.WorldToCell({px, py}), -1.0f);
  }
  for (const Eigen::Vector2d& p : f.wall_points) f.grid.AddLogOdds(f.grid.WorldToCell(p), 3.0f);
  return f;
}

// The wall points within 'range' of 'pose', in its frame (no occlusion: the field does not care).
std::vector<Eigen::Vector2d> PointsFrom(const Floor& f, const frontend::Pose2& pose, double range) {
  std::vector<Eigen::Vector2d> points;
  const frontend::Pose2 inverse = pose.Inverse();
  for (std::size_t i = 0; i < f.wall_points.size(); i += 7) {
    if ((f.wall_points[i] - pose.Translation()).norm() <= range) {
      points.push_back(inverse.TransformPoint(f.wall_points[i]));
    }
  }
  return points;
}

TEST(BranchAndBoundMatcherTest, PyramidLevelsAreTheFieldMaxPooled) {
  const Floor floor = MakeFloor();
  const LikelihoodField field(floor.grid, 0.0, 0.05);
  const FieldPyramid pyramid(field, 4);
  ASSERT_EQ(pyramid.depth(), 4);
  for (int h = 1; h <= 4; ++h) {
    const LikelihoodField expected = field.MaxPooled(1 << h);
    for (double px = -1.0; px < 41.0; px += 0.37) {
      for (double py = -1.0; py < 31.0; py += 0.41) {
        ASSERT_EQ(pyramid.level(h).At({px, py}), expected.At({px, py})) << "level " << h << " at " << px << ", " << py;
      }
    }
  }
}

// A revisit after large drift: the estimate is 11 m and 0.21 rad off the true pose, far beyond
// any lattice search, and the search over ±12 m, ±0.3 rad finds the true pose to a cell.
TEST(BranchAndBoundMatcherTest, FindsARevisitElevenMetresAndTwelveDegreesOff) {
  const Floor floor = MakeFloor();
  const LikelihoodField field(floor.grid, 0.0, 0.05);
  const FieldPyramid pyramid(field, 7);
  const frontend::Pose2 truth(22.3, 14.1, 0.6);
  const std::vector<Eigen::Vector2d> points = PointsFrom(floor, truth, 12.0);
  ASSERT_GT(points.size(), 200u);
  const frontend::Pose2 estimate(truth.x_m - 9.4, truth.y_m + 6.2, truth.theta_rad - 0.21);
  GlobalSearchOptions options;
  options.window_m = 12.0;
  options.window_rad = 0.3;
  const CorrelativeMatch match = SearchBranchAndBound(pyramid, points, estimate, options);
  ASSERT_TRUE(match.ok);
  // The lattice: whole cells from the estimate, and rotations that move a point 12 m out by a
  // cell (0.0042 rad): the best candidate is the lattice point nearest the truth, or next to it.
  EXPECT_NEAR(match.pose.x_m, truth.x_m, 0.051);
  EXPECT_NEAR(match.pose.y_m, truth.y_m, 0.051);
  EXPECT_NEAR(match.pose.theta_rad, truth.theta_rad, 0.0042);
  EXPECT_GT(match.score, 0.9);
  // With the window shrunk to 2 m the true pose is outside it: what is found there is poor.
  options.window_m = 2.0;
  const CorrelativeMatch near = SearchBranchAndBound(pyramid, points, estimate, options);
  EXPECT_TRUE(!near.ok || near.score < 0.6);
}

// Branch and bound prunes, it does not approximate: on a window small enough to score every
// candidate by hand it returns the same pose and the same score.
TEST(BranchAndBoundMatcherTest, GivesWhatScoringEveryCandidateGives) {
  const Floor floor = MakeFloor();
  const LikelihoodField field(floor.grid, 0.0, 0.05);
  const FieldPyramid pyramid(field, 4);
  const frontend::Pose2 truth(11.7, 8.2, -1.1);
  const std::vector<Eigen::Vector2d> points = PointsFrom(floor, truth, 8.0);
  const frontend::Pose2 estimate(truth.x_m + 0.33, truth.y_m - 0.21, truth.theta_rad + 0.017);
  GlobalSearchOptions options;
  options.window_m = 0.6;
  options.window_rad = 0.03;
  options.angular_step_rad = 0.01;
  options.min_score = 0.1;
  const CorrelativeMatch match = SearchBranchAndBound(pyramid, points, estimate, options);
  ASSERT_TRUE(match.ok);
  // Every candidate: rotation by rotation, row by row, the first of equal scores kept.
  const int cells = static_cast<int>(std::ceil(0.6 / field.resolution() - 1e-9));
  double best_score = -1.0;
  frontend::Pose2 best;
  for (int a = -3; a <= 3; ++a) {
    const double theta = estimate.theta_rad + a * 0.01;
    const Eigen::Rotation2Dd rotation(theta);
    for (int iy = -cells; iy <= cells; ++iy) {
      for (int ix = -cells; ix <= cells; ++ix) {
        double sum = 0.0;
        for (const Eigen::Vector2d& p : points) {
          const Eigen::Vector2i c = field.CellOf(rotation * p + estimate.Translation());
          sum += std::max(0.0f, field.ValueOfCell(c.x() + ix, c.y() + iy));
        }
        const double score = sum / static_cast<double>(points.size());
        if (score > best_score) {
          best_score = score;
          best = frontend::Pose2(estimate.x_m + ix * field.resolution(), estimate.y_m + iy * field.resolution(), theta);
        }
      }
    }
  }
  EXPECT_DOUBLE_EQ(match.score, best_score);
  EXPECT_DOUBLE_EQ(match.pose.x_m, best.x_m);
  EXPECT_DOUBLE_EQ(match.pose.y_m, best.y_m);
  EXPECT_DOUBLE_EQ(match.pose.theta_rad, best.theta_rad);
}

TEST(BranchAndBoundMatcherTest, PointsWhereTheMapKnowsNothingGiveNoMatch) {
  const Floor floor = MakeFloor();
  const FieldPyramid pyramid(LikelihoodField(floor.grid, 0.0, 0.05), 5);
  const std::vector<Eigen::Vector2d> far_away(50, Eigen::Vector2d(500.0, 500.0));
  EXPECT_FALSE(SearchBranchAndBound(pyramid, far_away, {}, {}).ok);
  EXPECT_FALSE(SearchBranchAndBound(pyramid, {}, {}, {}).ok);
  GlobalSearchOptions bad;
  bad.window_rad = 4.0;
  EXPECT_NE(bad.Validate(), "");
  EXPECT_EQ(GlobalSearchOptions{}.Validate(), "");
}

}  // namespace
}  // namespace contextslam::backend
