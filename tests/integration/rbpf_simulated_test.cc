// The contextSLAM particle filter (mapping/rbpf.h) on a simulated run of the store-like world
// (eval/worlds/store-like.yaml, Section 5.2): 10 × 7 m, three 1.8 m aisles, a six-text sign
// over the middle of each. Route 0 drives down and back every aisle, ~60 m in ~170 s.
//   1. Simulate the route (seeded) and turn the log into sensor frames and TRUEPOS truth.
//   2. Run the filter with context on every frame.
//   3. Compare its trajectory with the truth, frame by frame, and its best particle's context
//      map with the world's text positions.
//   4. Re-run on the first minute: same seed gives the same trajectory, with one or two threads.

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/simulator.h"
#include "eval/world_loader.h"
#include "frontend/sensor_frames.h"
#include "mapping/rbpf.h"
#include "tests/testing/same_trajectory.h"

namespace contextslam {
namespace {

using testing::ExpectSameTrajectory;

struct SimulatedRun {
  eval::World world;
  std::vector<frontend::SensorFrame> frames;
  std::vector<frontend::CarmenTruePose> truth;  // truth[i] is taken at frames[i]'s time
};

SimulatedRun Simulate(std::optional<double> duration_s) {
  SimulatedRun run;
  auto world = eval::LoadWorld(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml");
  EXPECT_TRUE(world.ok()) << world.error().ToString();
  run.world = world.value();
  eval::SimulatorOptions options;
  options.route = 0;
  options.seed = 1;
  options.duration_s = duration_s;
  auto simulation = eval::Simulate(run.world, options);
  EXPECT_TRUE(simulation.ok()) << simulation.error().ToString();
  run.frames = frontend::BuildSensorFrames(simulation.value().log);
  run.truth = frontend::TruePoses(simulation.value().log);
  return run;
}

// Feeds every frame to 'filter' and returns its trajectory, one pose per frame.
std::vector<frontend::StampedPose> RunFilter(const std::vector<frontend::SensorFrame>& frames, mapping::Rbpf* filter) {
  for (const auto& frame : frames) filter->ProcessFrame(frame);
  return filter->Result().trajectory;
}

// Route 0 once, filtered once with the default options (30 particles, context on) and seed 2;
// shared by the tests below.
class RbpfStoreRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new SimulatedRun(Simulate(std::nullopt));
    mapping::RbpfOptions options;
    options.seed = 2;
    options.threads = 1;
    filter_ = new mapping::Rbpf(options);
    trajectory_ = new std::vector<frontend::StampedPose>(RunFilter(run_->frames, filter_));
  }
  static void TearDownTestSuite() {
    delete trajectory_;
    delete filter_;
    delete run_;
  }

  // The world's texts: each sign's six at the sign's position, and the single landmarks.
  static std::multimap<std::string, Eigen::Vector2d> TrueTexts() {
    std::multimap<std::string, Eigen::Vector2d> texts;
    for (const auto& sign : run_->world.signs) {
      for (const auto& text : sign.texts) texts.emplace(text, sign.position_m.head<2>());
    }
    for (const auto& landmark : run_->world.landmarks) texts.emplace(landmark.text, landmark.position_m.head<2>());
    return texts;
  }

  static SimulatedRun* run_;
  static mapping::Rbpf* filter_;
  static std::vector<frontend::StampedPose>* trajectory_;
};
SimulatedRun* RbpfStoreRunTest::run_ = nullptr;
mapping::Rbpf* RbpfStoreRunTest::filter_ = nullptr;
std::vector<frontend::StampedPose>* RbpfStoreRunTest::trajectory_ = nullptr;

TEST_F(RbpfStoreRunTest, TrajectoryStaysNearTheTruthWhenDrivingTheStoreRoute) {
  // Result() gives one pose per frame, at the frame's time (and TRUEPOS one per frame too).
  const auto& frames = run_->frames;
  ASSERT_GT(frames.size(), 1000u);
  ASSERT_EQ(run_->truth.size(), frames.size());
  ASSERT_EQ(trajectory_->size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ((*trajectory_)[i].timestamp_s, frames[i].timestamp_s) << "frame " << i;
    ASSERT_NEAR(run_->truth[i].stamp.timestamp_s, frames[i].timestamp_s, 1e-9) << "frame " << i;
  }
  EXPECT_EQ(filter_->UpdateFrames().size(), frames.size());
  const auto& trajectory = *trajectory_;
  const auto& truth = run_->truth;
  // The filter starts at the first odometry pose, and the simulator's odometry frame starts at
  // the true start pose: the two trajectories share a frame, no alignment needed.
  EXPECT_LT((trajectory[0].pose.Translation() - truth[0].true_pose.Translation()).norm(), 0.01);
  // Errors of the filter and, for scale, of raw odometry (TRUEPOS carries both).
  double filter_sum = 0.0, odometry_sum = 0.0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Vector2d t = truth[i].true_pose.Translation();
    filter_sum += (trajectory[i].pose.Translation() - t).squaredNorm();
    odometry_sum += (truth[i].odom_pose.Translation() - t).squaredNorm();
  }
  const double n = static_cast<double>(trajectory.size());
  const double filter_rmse = std::sqrt(filter_sum / n), odometry_rmse = std::sqrt(odometry_sum / n);
  const frontend::Pose2& last = trajectory.back().pose;
  const frontend::Pose2& last_truth = truth.back().true_pose;
  // Tolerances. Each scan (271 beams, σ = 0.01 m, 10 m range) pins the pose against the
  // particle's map to about a quarter cell (tests/mapping/scan_matcher_test.cc), but the map
  // is built on the way, so the error is its drift: along an aisle the shelves fix y and the
  // heading well and x only through the walls in range. Odometry drift on this route (alphas
  // 0.05/0.01) gives an RMSE of ~0.2 m. We require what a working SLAM must deliver: an RMSE
  // within two cells (0.10 m) and at most half that of raw odometry (so dead reckoning fails),
  // and the end, back at the start after ~60 m, within three cells (0.15 m) and 0.05 rad (a
  // 0.05 rad error would misplace the 10 m beams by 0.5 m).
  EXPECT_LT(filter_rmse, 0.10) << "odometry RMSE " << odometry_rmse;
  EXPECT_LT(filter_rmse, 0.5 * odometry_rmse) << "filter RMSE " << filter_rmse;
  EXPECT_LT((last.Translation() - last_truth.Translation()).norm(), 0.15);
  EXPECT_LT(std::abs(frontend::NormalizeAngle(last.theta_rad - last_truth.theta_rad)), 0.05);
}

TEST_F(RbpfStoreRunTest, BestParticleMapsEveryStoreTextNearItsTruePosition) {
  const auto true_texts = TrueTexts();
  ASSERT_EQ(true_texts.size(), 20u);  // 3 signs × 6 texts + EXIT + WELCOME
  // A text seen many times (every one is seen ≥ ~10 times on this route) is off by the pose
  // error when it was seen (≤ ~0.1 m, as above) plus the camera noise averaged over its
  // detections (σr = 0.015 m, σθ = 0.025 rad at ≤ 3 m, so ≤ 0.075 m each, /√10 ≈ 0.025 m):
  // 0.15 m bounds both.
  const auto& landmarks = filter_->BestParticle().context->landmarks();
  for (const auto& [text, position] : true_texts) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& landmark : landmarks) {
      if (landmark.text == text) nearest = std::min(nearest, (landmark.mean_m - position).norm());
    }
    EXPECT_LT(nearest, 0.15) << text << " at " << position.transpose();
  }
}

TEST_F(RbpfStoreRunTest, EveryMappedTextLiesNearAPlaceWhereThatTextIs) {
  // Also landmarks made of a single detection (a duplicate started when a detection missed
  // the gate): pose error (≤ 0.1 m) plus three standard deviations of one detection
  // (3 × 0.075 m at 3 m) is 0.325 m; 0.35 m.
  // It also checks that a detection is placed with the odometry pose at its own timestamp, not
  // that of the frame it arrives with: the simulator stamps it up to one scan period (0.1 s)
  // earlier, and turning at 1 rad/s the frame's pose would rotate it by 0.1 rad (0.2–0.3 m at
  // 2–3 m), which with the pose error takes a one-detection landmark past 0.35 m.
  const auto true_texts = TrueTexts();
  for (const auto& landmark : filter_->BestParticle().context->landmarks()) {
    double nearest = std::numeric_limits<double>::infinity();
    const auto range = true_texts.equal_range(landmark.text);
    for (auto it = range.first; it != range.second; ++it)
      nearest = std::min(nearest, (landmark.mean_m - it->second).norm());
    EXPECT_LT(nearest, 0.35) << landmark.text << " mapped at " << landmark.mean_m.transpose() << " from "
                             << landmark.observations << " detection(s)";
  }
}

TEST(RbpfSimulatedTest, SameSeedGivesTheSameTrajectoryWithOneOrTwoThreads) {
  // The first minute (down the first aisle and back), with 10 particles to keep it short.
  const SimulatedRun run = Simulate(60.0);
  mapping::RbpfOptions options;
  options.particles = 10;
  options.seed = 9;
  options.threads = 1;
  mapping::Rbpf first(options), second(options);
  const auto a = RunFilter(run.frames, &first);
  const auto b = RunFilter(run.frames, &second);
  ASSERT_EQ(a.size(), run.frames.size());
  ExpectSameTrajectory(a, b);
  // The run must exercise what could break determinism: several updates and a resampling.
  ASSERT_GE(first.updates().size(), 10u);
  bool resampled = false;
  for (const auto& u : first.updates()) resampled = resampled || u.resampled;
  EXPECT_TRUE(resampled);

  options.threads = 2;
  mapping::Rbpf parallel(options);
  ExpectSameTrajectory(a, RunFilter(run.frames, &parallel));

  // A different seed gives a different trajectory (so the comparisons above can fail).
  options.seed = 10;
  mapping::Rbpf other(options);
  const auto c = RunFilter(run.frames, &other);
  bool differs = false;
  for (std::size_t i = 0; i < a.size() && !differs; ++i) differs = a[i].pose.x_m != c[i].pose.x_m;
  EXPECT_TRUE(differs);
}

// Odometry read in a burst: for a few scans during a turn the odometry stands still (their
// readings were taken, or stamped, before the motion), then catches up in one step, as a bag
// whose odometry is looked up by the scans' bunched stamps gives it. The scans between keep
// the turn; the step after them is more than a match may correct. The scan after the step is
// matched from where the last one was, and the filter keeps its heading. (Here the update the
// step sets off would also find the heading without that match; on the Intel bag, where such
// steps come in the middle of fast turns, it did not: 0.49 m relation error on seed 1.)
TEST(RbpfSimulatedTest, AnOdometryStepThatCatchesUpABurstIsMatchedFromThePreviousScan) {
  SimulatedRun run = Simulate(60.0);
  // The first frame turning faster than 0.05 rad a frame with six more turning after it, past the first 20 s (a map to
  // match against).
  std::size_t burst = 0;
  for (std::size_t i = 200; i + 8 < run.truth.size() && burst == 0; ++i) {
    bool turning = true;
    for (std::size_t j = i; j < i + 7; ++j) {
      const double turn =
          frontend::NormalizeAngle(run.truth[j].true_pose.theta_rad - run.truth[j - 1].true_pose.theta_rad);
      turning = turning && std::abs(turn) > 0.05;
    }
    if (turning) burst = i;
  }
  ASSERT_GT(burst, 0u) << "the route has no turn";
  constexpr std::size_t kHeld = 6;
  const double caught_up = frontend::NormalizeAngle(run.frames[burst + kHeld].odometry.pose.theta_rad -
                                                    run.frames[burst - 1].odometry.pose.theta_rad);
  ASSERT_GT(std::abs(caught_up), 0.3);  // more than the 0.2 rad a between-update match may correct
  for (std::size_t j = burst; j < burst + kHeld; ++j) run.frames[j].odometry = run.frames[burst - 1].odometry;

  mapping::RbpfOptions options;
  options.particles = 10;
  options.seed = 9;
  options.threads = 1;
  mapping::Rbpf filter(options);
  // The pose the filter gives for each frame as it comes (what a robot acts on).
  std::vector<frontend::Pose2> online;
  for (const auto& frame : run.frames) {
    filter.ProcessFrame(frame);
    online.push_back(filter.CurrentPose());
  }
  EXPECT_GT(filter.tracked_against_odometry(), 0u);
  // The heading at the step and just after it: within 0.05 rad of the truth (the untouched
  // run's own errors are a few hundredths); the step alone would put it 0.3 rad off.
  for (const std::size_t i : {burst + kHeld, burst + kHeld + 1, burst + kHeld + 2}) {
    EXPECT_LT(std::abs(frontend::NormalizeAngle(online[i].theta_rad - run.truth[i].true_pose.theta_rad)), 0.05)
        << "frame " << i;
  }
}

}  // namespace
}  // namespace contextslam
