// The particle filter's trajectory history over a long run: the past all particles share leaves
// their tree of nodes (so the tree stays small and its destruction shallow), and what Result()
// and UpdateTrajectory() give from it is still one pose per update, in order, at the update
// frames, ending at the best particle's pose.

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/sensor_frame.h"
#include "mapping/grid_image.h"
#include "mapping/rbpf.h"
#include "tests/testing/synthetic_room.h"

namespace contextslam {
namespace {

using frontend::Pose2;

// 'laps' laps of an ellipse around the room's middle, a scan every 5 cm of arc, odometry with
// 1 % scale error and a slight heading drift: the filter has something to correct and resamples
// now and then.
std::vector<frontend::SensorFrame> LapsOfTheRoom(int laps) {
  std::vector<frontend::SensorFrame> frames;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> jitter(0.0, 0.002);
  Pose2 odometry(3.0 + 1.7, 2.0, M_PI / 2);
  Pose2 previous_truth = odometry;
  const int steps_per_lap = 160;
  for (int i = 0; i <= laps * steps_per_lap; ++i) {
    const double a = 2.0 * M_PI * i / steps_per_lap;
    const Pose2 truth(3.0 + 1.7 * std::cos(a), 2.0 + 1.0 * std::sin(a),
                      std::atan2(1.0 * std::cos(a), -1.7 * std::sin(a)));
    if (i > 0) {
      Pose2 step = previous_truth.Between(truth);
      step = Pose2(step.x_m * 1.01 + jitter(rng), step.y_m + jitter(rng), step.theta_rad + 0.002 + jitter(rng));
      odometry = odometry.Compose(step);
    }
    previous_truth = truth;
    frontend::SensorFrame frame;
    frame.timestamp_s = 0.1 * i;
    frame.odometry.timestamp_s = frame.timestamp_s;
    frame.odometry.pose = odometry;
    frame.scan = testing::SyntheticScan(truth, 0.01, 1000 + static_cast<std::uint64_t>(i));
    frame.scan.timestamp_s = frame.timestamp_s;
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Ten particles, an update every 0.2 m or 0.2 rad, no context.
mapping::RbpfOptions FilterOptions() {
  mapping::RbpfOptions options;
  options.particles = 10;
  options.linear_update_m = 0.2;
  options.angular_update_rad = 0.2;
  options.use_context = false;
  options.seed = 3;
  return options;
}

class RbpfHistoryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    filter_ = new mapping::Rbpf(FilterOptions());
    frames_ = new std::vector<frontend::SensorFrame>(LapsOfTheRoom(6));
    std::size_t depth = 0;
    for (const frontend::SensorFrame& frame : *frames_) {
      filter_->ProcessFrame(frame);
      const std::size_t now = filter_->HistoryTreeDepth();
      if (now < depth) ++tree_cuts_;
      depth = now;
    }
  }
  static void TearDownTestSuite() {
    delete filter_;
    delete frames_;
  }
  static mapping::Rbpf* filter_;
  static std::vector<frontend::SensorFrame>* frames_;
  static std::size_t tree_cuts_;  // times the tree got shallower
};

mapping::Rbpf* RbpfHistoryTest::filter_ = nullptr;
std::vector<frontend::SensorFrame>* RbpfHistoryTest::frames_ = nullptr;
std::size_t RbpfHistoryTest::tree_cuts_ = 0;

TEST_F(RbpfHistoryTest, TheSharedPastLeavesTheTree) {
  std::size_t resamplings = 0;
  for (const mapping::RbpfUpdateRecord& u : filter_->updates()) resamplings += u.resampled ? 1 : 0;
  ASSERT_GT(filter_->updates().size(), 200u);  // ~6 laps of 8.6 m at one update per 0.2 m
  ASSERT_GT(resamplings, 10u) << "the run must resample for lineages to end";
  // Without settling, the tree would hold every update (its depth the update count + 1, never
  // shrinking).
  EXPECT_GE(tree_cuts_, 2u);
  EXPECT_LT(filter_->HistoryTreeDepth(), filter_->updates().size() / 2);
}

TEST_F(RbpfHistoryTest, UpdateTrajectoryHasEveryUpdateInOrder) {
  const std::vector<frontend::StampedPose> updates = filter_->UpdateTrajectory();
  const std::vector<bool> is_update = filter_->UpdateFrames();
  std::vector<double> update_stamps;
  for (std::size_t i = 0; i < frames_->size(); ++i) {
    if (is_update[i]) update_stamps.push_back((*frames_)[i].timestamp_s);
  }
  ASSERT_EQ(updates.size(), filter_->updates().size() + 1);  // the first frame counts as one
  ASSERT_EQ(updates.size(), update_stamps.size());
  for (std::size_t k = 0; k < updates.size(); ++k) EXPECT_EQ(updates[k].timestamp_s, update_stamps[k]) << k;
  const Pose2& best = filter_->BestParticle().pose;
  EXPECT_EQ(updates.back().pose.x_m, best.x_m);
  EXPECT_EQ(updates.back().pose.y_m, best.y_m);
  EXPECT_EQ(updates.back().pose.theta_rad, best.theta_rad);
}

TEST_F(RbpfHistoryTest, ResultPassesThroughTheUpdatePoses) {
  const std::vector<frontend::StampedPose> updates = filter_->UpdateTrajectory();
  const mapping::MappingResult result = filter_->Result();
  const std::vector<bool> is_update = filter_->UpdateFrames();
  ASSERT_EQ(result.trajectory.size(), frames_->size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < frames_->size(); ++i) {
    EXPECT_EQ(result.trajectory[i].timestamp_s, (*frames_)[i].timestamp_s);
    if (!is_update[i]) continue;
    EXPECT_EQ(result.trajectory[i].pose.x_m, updates[k].pose.x_m) << i;
    EXPECT_EQ(result.trajectory[i].pose.y_m, updates[k].pose.y_m) << i;
    ++k;
  }
  // And the poses are the room's: the filter kept the robot on its ellipse (odometry alone ends
  // ~0.8 m off after six laps of heading drift).
  const Pose2 last = result.trajectory.back().pose;
  EXPECT_NEAR(last.x_m, 4.7, 0.1);
  EXPECT_NEAR(last.y_m, 2.0, 0.1);
}

// A filter that keeps nothing per frame runs the same updates to the same map, and its Result()
// is its update poses and where it is now: a run of hours then holds 56 bytes an update and
// nothing a frame.
TEST_F(RbpfHistoryTest, WithoutFramePosesTheRunIsTheSameAndTheResultIsTheUpdatePoses) {
  mapping::RbpfOptions options = FilterOptions();
  options.frame_poses = false;
  mapping::Rbpf filter(options);
  for (const frontend::SensorFrame& frame : *frames_) filter.ProcessFrame(frame);
  EXPECT_EQ(filter.frames(), frames_->size());
  EXPECT_EQ(filter.UpdateFrames(), filter_->UpdateFrames());
  std::vector<frontend::StampedPose> expected = filter_->UpdateTrajectory();
  if (!filter_->UpdateFrames().back()) expected.push_back({frames_->back().timestamp_s, filter_->CurrentPose()});
  const mapping::MappingResult result = filter.Result();
  ASSERT_EQ(result.trajectory.size(), expected.size());
  ASSERT_LT(result.trajectory.size(), frames_->size() / 2);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(result.trajectory[k].timestamp_s, expected[k].timestamp_s) << k;
    EXPECT_EQ(result.trajectory[k].pose.x_m, expected[k].pose.x_m) << k;
    EXPECT_EQ(result.trajectory[k].pose.y_m, expected[k].pose.y_m) << k;
    EXPECT_EQ(result.trajectory[k].pose.theta_rad, expected[k].pose.theta_rad) << k;
  }
  EXPECT_EQ(mapping::FormatPgm(mapping::RenderGridImage(result.grid, mapping::GridImageOptions{})),
            mapping::FormatPgm(mapping::RenderGridImage(filter_->Result().grid, mapping::GridImageOptions{})));
}

}  // namespace
}  // namespace contextslam
