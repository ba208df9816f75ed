#include "backend/correlative_matcher.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "backend/likelihood_field.h"

namespace contextslam::backend {
namespace {

// An L-shaped set of walls (a 4 × 3 m corner plus a 0.5 m box) drawn straight into a grid as
// occupied cells, the cells between them free: the scan's end points are points on those walls.
struct Scene {
  mapping::OccupancyGrid grid;
  std::vector<Eigen::Vector2d> wall_points;  // world frame, every 0.02 m
};

Scene MakeScene() {
  Scene s;
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = static_cast<int>((b - a).norm() / 0.02);
    for (int i = 0; i <= n; ++i) s.wall_points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  wall({0.0, 0.0}, {4.0, 0.0});
  wall({0.0, 0.0}, {0.0, 3.0});
  wall({2.0, 1.5}, {2.5, 1.5});
  wall({2.5, 1.5}, {2.5, 2.0});
  for (double x = 0.05; x < 4.0; x += 0.05) {
    for (double y = 0.05; y < 3.0; y += 0.05) s.grid.AddLogOdds(s.grid.WorldToCell({x, y}), -1.0f);
  }
  for (const auto& p : s.wall_points) s.grid.AddLogOdds(s.grid.WorldToCell(p), 3.0f);
  return s;
}

// The wall points seen from 'pose', in its frame.
std::vector<Eigen::Vector2d> PointsFrom(const Scene& s, const frontend::Pose2& pose) {
  std::vector<Eigen::Vector2d> points;
  const frontend::Pose2 inverse = pose.Inverse();
  for (std::size_t i = 0; i < s.wall_points.size(); i += 3) points.push_back(inverse.TransformPoint(s.wall_points[i]));
  return points;
}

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
  for (const frontend::Pose2& start : {frontend::Pose2(1.4, 0.85, 0.37), frontend::Pose2(1.0, 1.2, 0.25),
                                       frontend::Pose2(0.95, 0.8, 0.3)}) {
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

}  // namespace
}  // namespace contextslam::backend
