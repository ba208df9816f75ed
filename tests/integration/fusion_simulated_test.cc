// The pose-graph backend (backend/fusion.h) on a simulated run of the store-like world, fed a
// trajectory that drifts: the true poses with their increments stretched by 1 % and turned by
// 2 mrad per metre, as wheel odometry does (the simulator's own odometry noise is of this kind).
// Loop closures, from re-read signs and from scans matched to earlier submaps, must pull the
// trajectory back towards the truth; the keyframe chain alone cannot.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/fusion.h"
#include "eval/simulator.h"
#include "eval/world_loader.h"
#include "frontend/sensor_frames.h"

namespace contextslam {
namespace {

struct DriftingRun {
  std::vector<frontend::SensorFrame> frames;
  std::vector<frontend::Pose2> truth;           // per frame
  std::vector<frontend::StampedPose> drifting;  // per frame
};

const DriftingRun& DriftRun() {
  static const DriftingRun run = [] {
    DriftingRun r;
    auto world = eval::LoadWorld(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml");
    EXPECT_TRUE(world.ok());
    eval::SimulatorOptions options;
    options.route = 0;
    options.seed = 1;
    auto simulation = eval::Simulate(world.value(), options);
    EXPECT_TRUE(simulation.ok());
    r.frames = frontend::BuildSensorFrames(simulation.value().log);
    for (const auto& t : frontend::TruePoses(simulation.value().log)) r.truth.push_back(t.true_pose);
    r.truth.resize(r.frames.size());
    frontend::Pose2 pose = r.truth.front();
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
      if (i > 0) {
        const frontend::Pose2 step = r.truth[i - 1].Between(r.truth[i]);
        const double length = std::hypot(step.x_m, step.y_m);
        pose = pose.Compose({1.01 * step.x_m, 1.01 * step.y_m, step.theta_rad + 0.002 * length});
      }
      r.drifting.push_back({r.frames[i].timestamp_s, pose});
    }
    return r;
  }();
  return run;
}

double RmseToTruth(const std::vector<frontend::StampedPose>& trajectory) {
  const DriftingRun& run = DriftRun();
  double sum = 0.0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    sum +=
        std::pow(trajectory[i].pose.x_m - run.truth[i].x_m, 2) + std::pow(trajectory[i].pose.y_m - run.truth[i].y_m, 2);
  }
  return std::sqrt(sum / static_cast<double>(trajectory.size()));
}

backend::FusionResult Fuse(bool scans, bool context) {
  const DriftingRun& run = DriftRun();
  backend::FusionOptions options;
  options.scan_closures.enabled = scans;
  options.context_closures = context;
  const mapping::ScanMatcher matcher{mapping::ScanMatcherOptions{}};
  auto fused = backend::FuseFilterResult(run.frames, run.drifting, matcher, {}, {}, options);
  EXPECT_TRUE(fused.ok()) << fused.error().ToString();
  return fused.value();
}

TEST(FusionSimulatedTest, TheDriftIsLargeEnoughToMatter) {
  // The drifting input is off by decimetres, well above what the tests below accept.
  EXPECT_GT(RmseToTruth(DriftRun().drifting), 0.2);  // 0.25 m measured
}

TEST(FusionSimulatedTest, ScanLoopClosuresPullTheDriftBack) {
  const backend::FusionResult fused = Fuse(true, false);
  ASSERT_EQ(fused.trajectory.size(), DriftRun().frames.size());
  EXPECT_GT(fused.closures.size(), 10u);
  // Measured 0.06 m of 0.25: scans see every aisle again, and the scan noise (0.01 m) is far
  // below the drift; 0.35 of the drift leaves room for a different world seed, not for a
  // backend that merely smooths.
  EXPECT_LT(RmseToTruth(fused.trajectory), 0.35 * RmseToTruth(DriftRun().drifting));
}

TEST(FusionSimulatedTest, WideSearchesOnTwoThreadsBuildTheGraphOfOneThread) {
  // The queries of keyframes up to the next scheduled solve are matched ahead of time, in
  // parallel; a closure from a widened window solves the graph at once and they are matched
  // afresh. Either way the graph must be the one of matching keyframe by keyframe on one thread
  // (which an assertion also checks: each prepared query started from the pose the graph holds).
  const DriftingRun& run = DriftRun();
  backend::FusionOptions options;
  options.context_closures = false;
  options.scan_closures.drift_m_per_m = 0.05;  // windows widen after 6 m of travel
  options.scan_closures.drift_rad_per_m = 0.002;
  options.scan_closures.widen_after_m = 0.0;
  const mapping::ScanMatcher matcher{mapping::ScanMatcherOptions{}};
  auto one = backend::FuseFilterResult(run.frames, run.drifting, matcher, {}, {}, options);
  options.threads = 2;
  auto two = backend::FuseFilterResult(run.frames, run.drifting, matcher, {}, {}, options);
  ASSERT_TRUE(one.ok() && two.ok());
  // More solves than the schedule's: widened closures were found and solved at once.
  const std::size_t scheduled = (one.value().keyframe_frames.size() - 1) / 50;
  EXPECT_GT(one.value().resolves, scheduled);
  EXPECT_EQ(two.value().resolves, one.value().resolves);
  ASSERT_EQ(two.value().closures.size(), one.value().closures.size());
  for (std::size_t i = 0; i < one.value().closures.size(); ++i) {
    EXPECT_EQ(two.value().closures[i].from_id, one.value().closures[i].from_id) << i;
    EXPECT_EQ(two.value().closures[i].to_id, one.value().closures[i].to_id) << i;
  }
  for (std::size_t i = 0; i < one.value().trajectory.size(); ++i) {
    ASSERT_EQ(two.value().trajectory[i].pose.x_m, one.value().trajectory[i].pose.x_m) << i;
    ASSERT_EQ(two.value().trajectory[i].pose.theta_rad, one.value().trajectory[i].pose.theta_rad) << i;
  }
  EXPECT_LT(RmseToTruth(one.value().trajectory), 0.35 * RmseToTruth(run.drifting));
}

TEST(FusionSimulatedTest, ReReadSignsPullTheDriftBack) {
  const backend::FusionResult fused = Fuse(false, true);
  std::size_t context_closures = 0;
  for (const auto& c : fused.closures) context_closures += c.kind == backend::LoopClosureKind::kContext ? 1 : 0;
  EXPECT_GT(context_closures, 0u);
  // Measured 0.16 m of 0.25: signs are few (three, six texts each, plus two single texts) and
  // read at 0.05 m / 0.05 rad, so they correct less than scans do.
  EXPECT_LT(RmseToTruth(fused.trajectory), 0.8 * RmseToTruth(DriftRun().drifting));
}

TEST(FusionSimulatedTest, WithoutClosuresTheGraphKeepsTheDrift) {
  const backend::FusionResult fused = Fuse(false, false);
  EXPECT_TRUE(fused.closures.empty());
  EXPECT_NEAR(RmseToTruth(fused.trajectory), RmseToTruth(DriftRun().drifting), 0.01);
}

TEST(FusionSimulatedTest, BothKindsTogetherAndTheCrossCheckSeesTheDriftingInputDisagree) {
  const backend::FusionResult fused = Fuse(true, true);
  EXPECT_LT(RmseToTruth(fused.trajectory), 0.35 * RmseToTruth(DriftRun().drifting));
  // The scene is static and the scans clean: few closures may end as outliers (those the drifting
  // chain strains most), not a large share.
  std::size_t outliers = 0;
  for (const auto& c : fused.closures) outliers += c.outlier ? 1 : 0;
  EXPECT_LT(outliers * 10, fused.closures.size());
  EXPECT_EQ(fused.cross_check.verdict, backend::CrossCheckVerdict::kDisagree);
  EXPECT_GT(fused.cross_check.max_translation_m, 0.25);
  EXPECT_EQ(fused.graph.poses.size(), fused.keyframe_frames.size());
}

TEST(FusionSimulatedTest, AFalseReReadingEndsAsAnOutlierAndDoesNotPullTheMapApart) {
  // Near the end of the run, a detection of a text seen early on is planted 1.2 m from where
  // that text stands (as a misread sign would be): inside the drift-widened gate, so it becomes
  // a loop closure, which the robust loss must let go.
  DriftingRun run = DriftRun();
  const backend::FusionResult clean = Fuse(true, true);
  const std::size_t frame = run.frames.size() - 20;
  // The text read longest before that frame, and where the clean solve put it (near the truth).
  std::map<std::string, std::size_t> last_seen;
  for (std::size_t i = 0; i < frame; ++i) {
    for (const auto& o : run.frames[i].context) last_seen[o.text] = i;
  }
  std::string text;
  for (const auto& [t, i] : last_seen) {
    if (text.empty() || i < last_seen[text]) text = t;
  }
  ASSERT_FALSE(text.empty());
  Eigen::Vector2d where = Eigen::Vector2d::Zero();
  for (const auto& l : clean.landmarks) {
    if (l.text == text) where = l.mean_m;
  }
  // Seen from the true pose, as a real (mis)reading would be.
  const Eigen::Vector2d in_robot = run.truth[frame].Inverse().TransformPoint(where + Eigen::Vector2d(1.2, 0.0));
  run.frames[frame].context.push_back({run.frames[frame].timestamp_s, text, {in_robot.x(), in_robot.y(), 1.5}});

  backend::FusionOptions options;
  const mapping::ScanMatcher matcher{mapping::ScanMatcherOptions{}};
  auto fused = backend::FuseFilterResult(run.frames, run.drifting, matcher, {}, {}, options);
  ASSERT_TRUE(fused.ok());
  bool planted_found = false, planted_is_outlier = false;
  for (const auto& c : fused.value().closures) {
    const std::size_t keyframe_frame = fused.value().keyframe_frames[static_cast<std::size_t>(c.from_id)];
    if (c.kind != backend::LoopClosureKind::kContext || keyframe_frame != frame) continue;
    planted_found = true;
    planted_is_outlier = c.outlier;
  }
  ASSERT_TRUE(planted_found) << "the planted detection did not become a loop closure";
  EXPECT_TRUE(planted_is_outlier);
  // Without the robust loss this one edge takes the RMSE from 0.06 to 0.11 m.
  EXPECT_LT(RmseToTruth(fused.value().trajectory), RmseToTruth(clean.trajectory) + 0.02);
}

}  // namespace
}  // namespace contextslam
