#include "mapping/scan_refinement.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/testing/synthetic_room.h"

namespace contextslam::mapping {
namespace {

using frontend::Pose2;

// Scans at known poses in the synthetic room, each given to the refinement from a pose off by a
// few centimetres and a few hundredths of a radian (as interpolation and proposal draws leave
// them), the last one by only a centimetre.
class ScanRefinementTest : public ::testing::Test {
 protected:
  ScanRefinementTest() : matcher_(ScanMatcherOptions()) {
    result_.grid = testing::RoomMap();
    for (std::size_t i = 0; i < truths_.size(); ++i) {
      frontend::SensorFrame frame;
      frame.timestamp_s = static_cast<double>(i);
      frame.scan = testing::SyntheticScan(truths_[i], 0.01, 40 + i);
      frames_.push_back(frame);
      const Pose2& t = truths_[i];
      const Pose2& e = errors_[i];
      result_.trajectory.push_back({frame.timestamp_s, Pose2(t.x_m + e.x_m, t.y_m + e.y_m, t.theta_rad + e.theta_rad)});
    }
  }

  const std::vector<Pose2> truths_ = {{2.8, 1.8, 0.2}, {1.5, 2.2, -0.4}, {4.0, 1.2, 1.1}, {3.3, 2.6, 2.5}};
  const std::vector<Pose2> errors_ = {{0.04, -0.03, 0.03}, {-0.05, 0.02, -0.04}, {0.0, 0.05, 0.02}, {0.01, 0.0, 0.0}};
  std::vector<frontend::SensorFrame> frames_;
  ScanMatcher matcher_;
  MappingResult result_;
};

// The score alone: these starts are a whole cell off, further than odometry between two scans
// leaves a pose.
ScanRefinementOptions ScoreOnly() {
  ScanRefinementOptions options;
  options.linear_odometry_reliability = 0.0;
  return options;
}

TEST_F(ScanRefinementTest, EveryFrameMovesOntoTheMap) {
  EXPECT_EQ(RefineScansOnFinalMap(frames_, matcher_, ScoreOnly(), &result_), truths_.size());
  // The tolerances of the scan matcher's own tests (half a cell, 0.02 rad; see
  // scan_matcher_test.cc), under the errors most frames started with.
  for (std::size_t i = 0; i < truths_.size(); ++i) {
    const Pose2& pose = result_.trajectory[i].pose;
    EXPECT_NEAR(pose.x_m, truths_[i].x_m, 0.025) << i;
    EXPECT_NEAR(pose.y_m, truths_[i].y_m, 0.025) << i;
    EXPECT_NEAR(frontend::NormalizeAngle(pose.theta_rad - truths_[i].theta_rad), 0.0, 0.02) << i;
  }
  // The frames that started furthest off got closer.
  for (std::size_t i = 0; i < 3; ++i) {
    const Pose2& pose = result_.trajectory[i].pose;
    EXPECT_LT(std::hypot(pose.x_m - truths_[i].x_m, pose.y_m - truths_[i].y_m),
              std::hypot(errors_[i].x_m, errors_[i].y_m))
        << i;
  }
}

TEST_F(ScanRefinementTest, AMatchBeyondTheLimitsIsNotTaken) {
  ScanRefinementOptions options = ScoreOnly();
  options.max_shift_m = 0.02;  // the first three must move 0.04–0.05 m, the last 0.01 m
  EXPECT_EQ(RefineScansOnFinalMap(frames_, matcher_, options, &result_), 1u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(result_.trajectory[i].pose.x_m, truths_[i].x_m + errors_[i].x_m) << i;
    EXPECT_DOUBLE_EQ(result_.trajectory[i].pose.theta_rad, truths_[i].theta_rad + errors_[i].theta_rad) << i;
  }
  const Pose2& moved = result_.trajectory[3].pose;
  EXPECT_FALSE(moved.x_m == truths_[3].x_m + errors_[3].x_m && moved.y_m == truths_[3].y_m &&
               moved.theta_rad == truths_[3].theta_rad);
}

TEST_F(ScanRefinementTest, AStrongOdometryReliabilityHoldsEveryFrameAtItsStart) {
  ScanRefinementOptions options;
  options.linear_odometry_reliability = 1e4;  // 1 cm from the start costs 63 % of the score
  RefineScansOnFinalMap(frames_, matcher_, options, &result_);
  for (std::size_t i = 0; i < truths_.size(); ++i) {
    const Pose2& pose = result_.trajectory[i].pose;
    EXPECT_LT(std::hypot(pose.x_m - truths_[i].x_m - errors_[i].x_m, pose.y_m - truths_[i].y_m - errors_[i].y_m), 0.01)
        << i;
  }
}

TEST_F(ScanRefinementTest, TheRefinementHalvesTheStepsItsOwnNumberOfTimes) {
  ScanMatcherOptions unrefined;
  unrefined.refinements = 0;  // this matcher alone never goes below its first, 5 cm step
  const ScanMatcher matcher(unrefined);
  ScanRefinementOptions options = ScoreOnly();
  options.refinements = 0;
  MappingResult coarse = result_;
  RefineScansOnFinalMap(frames_, matcher, options, &coarse);
  options.refinements = 5;
  RefineScansOnFinalMap(frames_, matcher, options, &result_);
  auto on_lattice = [](double offset, double step) {
    return std::abs(offset / step - std::round(offset / step)) < 1e-6;
  };
  bool some_frame_finer = false;
  for (std::size_t i = 0; i < truths_.size(); ++i) {
    const Pose2 start(truths_[i].x_m + errors_[i].x_m, truths_[i].y_m + errors_[i].y_m,
                      truths_[i].theta_rad + errors_[i].theta_rad);
    // Without halvings every move is a whole first step from the start.
    const Pose2& c = coarse.trajectory[i].pose;
    EXPECT_TRUE(on_lattice(c.x_m - start.x_m, unrefined.linear_step_m)) << i;
    EXPECT_TRUE(on_lattice(c.y_m - start.y_m, unrefined.linear_step_m)) << i;
    const Pose2& fine = result_.trajectory[i].pose;
    some_frame_finer |= !on_lattice(fine.x_m - start.x_m, unrefined.linear_step_m) ||
                        !on_lattice(fine.y_m - start.y_m, unrefined.linear_step_m);
    EXPECT_NEAR(fine.x_m, truths_[i].x_m, 0.025) << i;
    EXPECT_NEAR(fine.y_m, truths_[i].y_m, 0.025) << i;
  }
  EXPECT_TRUE(some_frame_finer);
}

TEST_F(ScanRefinementTest, ThreadsDoNotChangeTheResult) {
  MappingResult two_threads = result_;
  ScanRefinementOptions options;
  RefineScansOnFinalMap(frames_, matcher_, options, &result_);
  options.threads = 2;
  RefineScansOnFinalMap(frames_, matcher_, options, &two_threads);
  for (std::size_t i = 0; i < truths_.size(); ++i) {
    EXPECT_EQ(two_threads.trajectory[i].pose.x_m, result_.trajectory[i].pose.x_m) << i;
    EXPECT_EQ(two_threads.trajectory[i].pose.y_m, result_.trajectory[i].pose.y_m) << i;
    EXPECT_EQ(two_threads.trajectory[i].pose.theta_rad, result_.trajectory[i].pose.theta_rad) << i;
  }
}

TEST_F(ScanRefinementTest, DisabledLeavesEveryPose) {
  ScanRefinementOptions options;
  options.enabled = false;
  EXPECT_EQ(RefineScansOnFinalMap(frames_, matcher_, options, &result_), 0u);
  EXPECT_DOUBLE_EQ(result_.trajectory[0].pose.x_m, truths_[0].x_m + errors_[0].x_m);
}

}  // namespace
}  // namespace contextslam::mapping
