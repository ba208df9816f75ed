// The passes of a run agree when their poses are right: a wrong loop closure bends the second
// pass across the first's free space, and the comparison that decides whether the fused map
// falls back to the filter's sees it.
#include "backend/map_consistency.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "backend/fused_map.h"
#include "backend/graph_optimizer.h"
#include "backend/pose_graph.h"
#include "tests/testing/synthetic_room.h"

namespace contextslam::backend {
namespace {

using frontend::Pose2;

// Down the room at y = 1.9 from x = 2.0 to 3.8 and back: two passes over the same walls.
std::vector<Pose2> ThereAndBack() {
  std::vector<Pose2> poses;
  for (int i = 0; i <= 18; ++i) poses.push_back({2.0 + 0.1 * i, 1.9, 0.2});
  for (int i = 18; i >= 0; --i) poses.push_back({2.0 + 0.1 * i, 2.0, M_PI + 0.2});
  return poses;
}

std::vector<frontend::SensorFrame> FramesAt(const std::vector<Pose2>& poses) {
  std::vector<frontend::SensorFrame> frames(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    frames[i].timestamp_s = 0.1 * static_cast<double>(i);
    frames[i].scan = testing::SyntheticScan(poses[i], 0.01, 500 + i);
  }
  return frames;
}

std::vector<frontend::StampedPose> Stamped(const std::vector<Pose2>& poses) {
  std::vector<frontend::StampedPose> trajectory;
  for (std::size_t i = 0; i < poses.size(); ++i) trajectory.push_back({0.1 * static_cast<double>(i), poses[i]});
  return trajectory;
}

MapConsistency Measure(const std::vector<frontend::SensorFrame>& frames, const std::vector<Pose2>& poses) {
  return MeasureMapConsistency(frames, Stamped(poses), mapping::ScanInsertionOptions{}, MapConsistencyOptions{});
}

// The second pass moved by 'by' (a pose p becomes by ⊕ p), as a wrong closure at its end would.
std::vector<Pose2> SecondPassMoved(std::vector<Pose2> poses, const Pose2& by) {
  for (std::size_t i = poses.size() / 2; i < poses.size(); ++i) poses[i] = by.Compose(poses[i]);
  return poses;
}

TEST(MapConsistencyTest, TheTruePosesAgreeAndAMovedPassDoesNot) {
  const std::vector<Pose2> truth = ThereAndBack();
  const auto frames = FramesAt(truth);
  const MapConsistency right = Measure(frames, truth);
  const MapConsistency moved = Measure(frames, SecondPassMoved(truth, {0.3, 0.2, 0.0}));
  const MapConsistency turned = Measure(frames, SecondPassMoved(truth, {0.0, 0.0, 0.05}));
  // Walls seen by every block: an endpoint is compared with several other blocks.
  EXPECT_GT(right.comparisons, frames.size() * 180);
  // 1 cm range noise against 10 cm cells: comparisons fall on or next to the other blocks' walls.
  EXPECT_LT(right.mean_misfit_m, 0.02);
  // The second pass 0.2 m off the horizontal walls and 0.3 m off the vertical ones: about half
  // of the comparisons are between the passes.
  EXPECT_GT(moved.mean_misfit_m, 0.05);
  // 0.05 rad turns walls 3 m away by 0.15 m.
  EXPECT_GT(turned.mean_misfit_m, right.mean_misfit_m + 0.03);
}

TEST(MapConsistencyTest, MovingTheWholeRunChangesNothing) {
  const std::vector<Pose2> truth = ThereAndBack();
  const auto frames = FramesAt(truth);
  std::vector<Pose2> shifted = truth;
  for (Pose2& pose : shifted) pose = Pose2{1.0, -2.0, 0.0}.Compose(pose);  // by whole cells
  const MapConsistency right = Measure(frames, truth);
  const MapConsistency moved = Measure(frames, shifted);
  // Up to rounding at the cells' edges.
  EXPECT_NEAR(static_cast<double>(moved.comparisons), static_cast<double>(right.comparisons),
              0.01 * static_cast<double>(right.comparisons));
  EXPECT_NEAR(moved.mean_misfit_m, right.mean_misfit_m, 0.05 * right.mean_misfit_m);
}

TEST(MapConsistencyTest, BeamsOnPeopleAreLeftOut) {
  const std::vector<Pose2> truth = ThereAndBack();
  auto frames = FramesAt(truth);
  const MapConsistency clean = Measure(frames, truth);
  // A person 0.8 m ahead of the robot in the second pass: 20 beams stop short of the wall.
  for (std::size_t i = truth.size() / 2; i < truth.size(); ++i) {
    frontend::LaserScan& scan = frames[i].scan;
    scan.static_weights.assign(scan.size(), 1.0f);
    for (std::size_t beam = 170; beam < 190; ++beam) scan.ranges_m[beam] = std::min(scan.ranges_m[beam], 0.8f);
  }
  EXPECT_GT(Measure(frames, truth).mean_misfit_m, clean.mean_misfit_m + 0.005);
  for (std::size_t i = truth.size() / 2; i < truth.size(); ++i) {
    for (std::size_t beam = 170; beam < 190; ++beam) frames[i].scan.static_weights[beam] = 0.0f;  // a leg detector's
  }
  const MapConsistency without_people = Measure(frames, truth);
  EXPECT_LT(without_people.mean_misfit_m, clean.mean_misfit_m + 0.002);
}

// The run as a pose graph: its motion between consecutive poses (exact), and one loop closure
// from the last pose to the first that claims they are 0.5 m apart along x; they are 0.1 m apart.
PoseGraph GraphWithAWrongClosure(const std::vector<Pose2>& truth) {
  PoseGraph graph;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    graph.poses.push_back({static_cast<int>(i), truth[i].x_m, truth[i].y_m, truth[i].theta_rad});
  }
  const auto edge = [](int from, int to, const Pose2& motion, double information, bool robust) {
    Se2Edge e{from, to, motion.x_m, motion.y_m, motion.theta_rad, information * Eigen::Matrix3d::Identity(), robust};
    return e;
  };
  for (std::size_t i = 1; i < truth.size(); ++i) {
    graph.pose_edges.push_back(
        edge(static_cast<int>(i - 1), static_cast<int>(i), truth[i - 1].Between(truth[i]), 1e5, false));
  }
  const Pose2 wrong = truth.back().Between(Pose2{truth.front().x_m + 0.5, truth.front().y_m, truth.front().theta_rad});
  graph.pose_edges.push_back(edge(static_cast<int>(truth.size() - 1), 0, wrong, 1e4, true));
  graph.fixed_ids.insert(0);
  return graph;
}

std::vector<Pose2> Solved(PoseGraph graph, RobustLoss loss) {
  GraphOptimizerOptions options;
  options.robust_loss = loss;
  auto summary = OptimizeGraph(options, "wrong closure", &graph);
  EXPECT_TRUE(summary && summary.value().usable);
  std::vector<Pose2> poses;
  for (const Se2Vertex& vertex : graph.poses) poses.push_back(ToPose(vertex));
  return poses;
}

TEST(MapConsistencyTest, AWrongClosureTheLossLetsGoNeedsNoFallBackOneItKeepsDoes) {
  const std::vector<Pose2> truth = ThereAndBack();
  const auto frames = FramesAt(truth);
  const FusedMapOptions options;
  const MapConsistency filter = Measure(frames, truth);  // the filter's estimate: right

  // Under the robust loss the closure is an outlier: its χ² stays far above the 99 % bound of
  // 3 degrees of freedom, the graph keeps the filter's shape and is published.
  PoseGraph robust = GraphWithAWrongClosure(truth);
  const std::vector<Pose2> kept = Solved(robust, RobustLoss::kCauchy);
  for (std::size_t i = 0; i < truth.size(); ++i)
    robust.poses[i] = {static_cast<int>(i), kept[i].x_m, kept[i].y_m, kept[i].theta_rad};
  EXPECT_GT(EdgeChiSquared(robust).at(truth.size() - 1), 11.34);
  EXPECT_FALSE(FusedMapIsLessConsistent(filter, Measure(frames, kept), options));

  // Without it the closure bends the run; the fused map falls back to the filter's.
  const std::vector<Pose2> bent = Solved(GraphWithAWrongClosure(truth), RobustLoss::kNone);
  EXPECT_GT((bent.back().Translation() - truth.back().Translation()).norm(), 0.2);
  EXPECT_TRUE(FusedMapIsLessConsistent(filter, Measure(frames, bent), options));
}

}  // namespace
}  // namespace contextslam::backend
