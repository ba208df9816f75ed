#include "backend/fused_map.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/synthetic_room.h"

namespace contextslam::backend {
namespace {

using frontend::Pose2;

// Forty frames crossing the room, every fourth a keyframe at its true pose; the frames between
// start 2-3 cm and 0.01 rad off the truth, alternately to either side, as an interpolation
// between keyframes might leave them.
struct RoomRun {
  std::vector<frontend::SensorFrame> frames;
  std::vector<Pose2> truth;
  std::vector<frontend::StampedPose> start;
  std::vector<std::size_t> keyframes;
};

RoomRun CrossTheRoom() {
  RoomRun run;
  for (std::size_t i = 0; i < 40; ++i) {
    const double t = static_cast<double>(i) / 39.0;
    const Pose2 truth(0.8 + 4.0 * t, 1.8 + 0.4 * t, 0.2 * t);
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    frontend::SensorFrame frame;
    frame.scan = testing::SyntheticScan(truth, 0.01, 200 + i);
    frame.odometry.pose = truth;
    run.frames.push_back(frame);
    run.truth.push_back(truth);
    const bool keyframe = i % 4 == 0 || i == 39;
    if (keyframe) run.keyframes.push_back(i);
    run.start.push_back(
        {0.1 * static_cast<double>(i),
         keyframe ? truth : Pose2(truth.x_m + 0.02 * side, truth.y_m - 0.03 * side, truth.theta_rad + 0.01 * side)});
  }
  return run;
}

mapping::MappingResult Fuse(const RoomRun& run, int threads, FusedMapReport* report, bool anchor = true) {
  FusedMapOptions options;
  options.refinement.threads = threads;
  options.refinement.neighbour_starts = 0;
  options.anchor_to_start = anchor;
  return BuildFusedMap(run.frames, run.start, run.keyframes, {}, {}, {}, options, run.truth.front(), report);
}

double MeanError(const std::vector<frontend::StampedPose>& poses, const std::vector<Pose2>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    sum += std::hypot(poses[i].pose.x_m - truth[i].x_m, poses[i].pose.y_m - truth[i].y_m);
  }
  return sum / static_cast<double>(truth.size());
}

TEST(FusedMapTest, AlignsTheScansAndInsertsEachAtItsAlignedPose) {
  const RoomRun run = CrossTheRoom();
  FusedMapReport report;
  const mapping::MappingResult fused = Fuse(run, 2, &report);
  const std::size_t aligned = report.aligned_scans;
  ASSERT_EQ(fused.trajectory.size(), run.frames.size());
  EXPECT_GT(aligned, run.frames.size() / 2);
  // Closer to the truth than where the poses started: the keyframes' map is right, and the
  // frames between are pulled onto it. Not all the way: each round moves even a keyframe that
  // starts at the truth by a few millimetres and milliradians (the field is of 5 cm cells), and
  // over the rounds the run turns a little about its middle (1.4 cm mean error here, from 3.6).
  double start_error = 0.0, fused_error = 0.0;
  for (std::size_t i = 0; i < run.truth.size(); ++i) {
    start_error += std::hypot(run.start[i].pose.x_m - run.truth[i].x_m, run.start[i].pose.y_m - run.truth[i].y_m);
    fused_error +=
        std::hypot(fused.trajectory[i].pose.x_m - run.truth[i].x_m, fused.trajectory[i].pose.y_m - run.truth[i].y_m);
  }
  EXPECT_LT(fused_error, 0.6 * start_error);
  // The grid is every scan inserted, in frame order, at its final pose: the insertion that runs
  // beside the alignments leaves the same grid as inserting afterwards would.
  mapping::OccupancyGrid expected;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    mapping::InsertScan(fused.trajectory[i].pose, run.frames[i].scan, {}, &expected);
  }
  const mapping::CellBox box = expected.KnownBounds();
  ASSERT_FALSE(box.empty);
  for (int y = box.min.y - 1; y <= box.max.y + 1; ++y) {
    for (int x = box.min.x - 1; x <= box.max.x + 1; ++x) {
      ASSERT_EQ(fused.grid.LogOdds({x, y}), expected.LogOdds({x, y})) << "cell " << x << ", " << y;
    }
  }
  // And the thread count changes nothing.
  FusedMapReport report_one;
  const mapping::MappingResult one = Fuse(run, 1, &report_one);
  EXPECT_EQ(report_one.aligned_scans, aligned);
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    EXPECT_EQ(one.trajectory[i].pose.x_m, fused.trajectory[i].pose.x_m);
    EXPECT_EQ(one.trajectory[i].pose.theta_rad, fused.trajectory[i].pose.theta_rad);
  }
}

// A graph whose frame slid off the start (every pose moved by the same few centimetres and a
// degree, as gauge drift leaves it) gives a map that is right in itself but misplaced: the
// first scan, aligned on it, lies off the start by that motion, and moving it back there puts
// the whole run back on the truth.
TEST(FusedMapTest, MovesTheMapSoThatTheFirstScanLiesAtTheStart) {
  RoomRun run = CrossTheRoom();
  const Pose2 drift(0.06, -0.04, 0.015);
  for (frontend::StampedPose& p : run.start) p.pose = drift.Compose(p.pose);
  FusedMapReport kept, moved;
  const mapping::MappingResult in_graph_frame = Fuse(run, 2, &kept, false);
  const mapping::MappingResult anchored = Fuse(run, 2, &moved, true);
  EXPECT_FALSE(kept.anchored);
  ASSERT_TRUE(moved.anchored);
  // The first scan lies at the start, to rounding.
  EXPECT_NEAR(anchored.trajectory[0].pose.x_m, run.truth[0].x_m, 1e-9);
  EXPECT_NEAR(anchored.trajectory[0].pose.y_m, run.truth[0].y_m, 1e-9);
  EXPECT_NEAR(anchored.trajectory[0].pose.theta_rad, run.truth[0].theta_rad, 1e-9);
  // The motion is rigid: every anchored pose is the unanchored one moved by moved_by.
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Pose2 expected = moved.moved_by.Compose(in_graph_frame.trajectory[i].pose);
    EXPECT_NEAR(anchored.trajectory[i].pose.x_m, expected.x_m, 1e-9) << "frame " << i;
    EXPECT_NEAR(anchored.trajectory[i].pose.y_m, expected.y_m, 1e-9) << "frame " << i;
    EXPECT_NEAR(anchored.trajectory[i].pose.theta_rad, expected.theta_rad, 1e-9) << "frame " << i;
  }
  // It undoes the drift (3.3 cm mean error in the graph's frame, 3.5 mm anchored), and the grid
  // is drawn where the poses went.
  EXPECT_GT(MeanError(in_graph_frame.trajectory, run.truth), 0.025);
  EXPECT_LT(MeanError(anchored.trajectory, run.truth), 0.01);
  const mapping::CellBox box = anchored.grid.KnownBounds();
  ASSERT_FALSE(box.empty);
  mapping::OccupancyGrid expected;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    mapping::InsertScan(anchored.trajectory[i].pose, run.frames[i].scan, {}, &expected);
  }
  for (int y = box.min.y; y <= box.max.y; ++y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      ASSERT_EQ(anchored.grid.LogOdds({x, y}), expected.LogOdds({x, y})) << "cell " << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace contextslam::backend
