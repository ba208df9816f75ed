#include "backend/online_fusion.h"

#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "mapping/scan_matcher.h"

namespace contextslam::backend {
namespace {

using frontend::Pose2;

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// A robot driving an 8 m square anticlockwise in 0.5 m steps, a filter update every second step.
// The filter's (and the odometry's) heading drifts by 'drift_rad' per step, so the loop does not
// close by itself; a sign at the start is read at the first frame and again at the last.
class OnlineFusionTest : public ::testing::Test {
 protected:
  static constexpr int kSteps = 64;
  static constexpr double kStep = 0.5;
  static constexpr double kDrift = 0.003;

  void SetUp() override {
    Pose2 truth(0.0, 0.0, 0.0);
    Pose2 filter = truth;
    for (int i = 0; i <= kSteps; ++i) {
      if (i > 0) {
        const bool corner = i % 16 == 0;
        const Pose2 step(kStep, 0.0, corner ? M_PI / 2 : 0.0);
        truth = truth.Compose(step);
        filter = filter.Compose(Pose2(kStep, 0.0, step.theta_rad + kDrift));
      }
      truths_.push_back(truth);
      filters_.push_back(filter);
      frontend::SensorFrame frame;
      frame.timestamp_s = i;
      frame.odometry.pose = filter;
      if (i == 0 || i == kSteps) {
        // The sign, 1 m ahead and 1 m to the right of the start, in the robot's frame.
        const Eigen::Vector2d in_robot = truth.Inverse().TransformPoint({1.0, -1.0});
        frame.context.push_back({frame.timestamp_s, "EXIT", {in_robot.x(), in_robot.y(), 1.5}});
      }
      frames_.push_back(frame);
    }
    options_.scan_closures.enabled = false;
  }

  // Feeds frames [0, end) to 'fusion'.
  void Feed(OnlineFusion* fusion, int begin, int end) {
    for (int i = begin; i < end; ++i) {
      if (i % 2 == 0 || i == kSteps) updates_.push_back(filters_[i]);
      auto added = fusion->AddFrame(frames_[i], filters_[i], i % 2 == 0 || i == kSteps ? &updates_ : nullptr);
      ASSERT_TRUE(added) << added.error().ToString();
    }
  }

  std::vector<frontend::SensorFrame> frames_;
  std::vector<Pose2> truths_, filters_, updates_;
  FusionOptions options_;
  mapping::ScanMatcher matcher_{mapping::ScanMatcherOptions{}};
};

TEST_F(OnlineFusionTest, ARereadSignCorrectsTheLatestPoseAtOnce) {
  OnlineFusion fusion(options_, matcher_, {}, {});
  Feed(&fusion, 0, kSteps);
  // Without a loop the graph holds the filter's chain: the pose is the filter's.
  EXPECT_EQ(fusion.loop_closures(), 0u);
  EXPECT_LT(Distance(fusion.CorrectedPose(), filters_[kSteps - 1]), 1e-6);
  const std::size_t solves_before = fusion.solves();
  const double filter_error = Distance(filters_[kSteps], truths_[kSteps]);
  ASSERT_GT(filter_error, 0.5) << "the drift must be large enough for the test to mean something";

  Feed(&fusion, kSteps, kSteps + 1);
  EXPECT_EQ(fusion.loop_closures(), 1u);
  EXPECT_GT(fusion.solves(), solves_before) << "a loop closure is solved at once";
  const double corrected_error = Distance(fusion.CorrectedPose(), truths_[kSteps]);
  // The sign is read from 1.4 m with a 0.1 m floor on its noise: the end comes back to within a
  // few of those floors, against the filter's metre.
  EXPECT_LT(corrected_error, 0.25 * filter_error) << "filter " << filter_error << " m, graph " << corrected_error;
  EXPECT_EQ(fusion.cross_check().verdict, CrossCheckVerdict::kDisagree);
  ASSERT_EQ(fusion.Landmarks().size(), 1u);
  EXPECT_EQ(fusion.Landmarks()[0].observations, 2);
}

// Lifelong, a re-solve moves the latest keyframes only: the re-read sign corrects the last 24 of
// the loop's 33, its start stays where the filter put it; SolveWhole() then spreads the
// correction over the whole loop, as the graph that solves everything does at once.
TEST_F(OnlineFusionTest, LifelongReSolvesMoveOnlyTheLatestKeyframesUntilTheWholeIsSolved) {
  constexpr std::size_t kWindow = 24;
  options_.online_lifelong_window_keyframes = static_cast<int>(kWindow);
  OnlineFusion lifelong(options_, matcher_, {}, {}, /*lifelong=*/true);
  Feed(&lifelong, 0, kSteps + 1);
  updates_.clear();
  OnlineFusion whole(options_, matcher_, {}, {});
  Feed(&whole, 0, kSteps + 1);
  ASSERT_EQ(lifelong.loop_closures(), 1u);
  const std::vector<frontend::StampedPose> windowed = lifelong.KeyframeTrajectory();
  const std::size_t keyframes = windowed.size();
  ASSERT_EQ(keyframes, static_cast<std::size_t>(kSteps / 2 + 1));
  for (std::size_t k = 0; k + kWindow < keyframes; ++k) {
    EXPECT_LT(Distance(windowed[k].pose, filters_[2 * k]), 1e-9) << "held keyframe " << k;
  }
  EXPECT_LT(Distance(lifelong.CorrectedPose(), truths_[kSteps]), 0.25 * Distance(filters_[kSteps], truths_[kSteps]))
      << "the window alone still brings the end back to the sign";
  const std::vector<frontend::StampedPose> spread = whole.KeyframeTrajectory();
  EXPECT_GT(Distance(spread[keyframes / 2].pose, filters_[keyframes - 1]), 0.1) << "the whole graph moves mid-loop";

  ASSERT_TRUE(lifelong.SolveWhole());
  const std::vector<frontend::StampedPose> solved = lifelong.KeyframeTrajectory();
  for (std::size_t k = 0; k < keyframes; ++k) {
    EXPECT_LT(Distance(solved[k].pose, spread[k].pose), 0.02) << "keyframe " << k;
  }
}

TEST_F(OnlineFusionTest, FollowsTheBestParticleWhenItChanges) {
  OnlineFusion fusion(options_, matcher_, {}, {});
  Feed(&fusion, 0, 20);
  // A new best particle: its past poses differ from the old one's by a turn at the start.
  const Pose2 turn(0.0, 0.0, 0.05);
  for (std::size_t k = 1; k < updates_.size(); ++k) updates_[k] = turn.Compose(updates_[k]);
  const Pose2 next = turn.Compose(filters_[20]);
  updates_.push_back(next);
  ASSERT_TRUE(fusion.AddFrame(frames_[20], next, &updates_));
  EXPECT_EQ(fusion.rebuilt_edges(), 9u) << "every edge between the ten keyframes so far touches a moved one";
  // Without a loop closure the graph is the new particle's chain at once.
  EXPECT_LT(Distance(fusion.CorrectedPose(), next), 1e-9);
  EXPECT_GT(Distance(next, filters_[20]), 0.3) << "the new chain is elsewhere";
}

// Lifelong, a sign read at every frame keeps a bounded number of detection edges: the first half
// of the cap and the latest; its covariance is that of the detections kept.
TEST_F(OnlineFusionTest, LifelongLandmarksKeepABoundedNumberOfDetections) {
  for (auto& frame : frames_) {
    if (frame.context.empty()) {
      frame.context.push_back({frame.timestamp_s, "AISLE 1", {2.0, 1.0, 1.5}});  // moves with the robot
    }
  }
  options_.context.loop_min_distance_m = 1e6;       // no loop closure: nothing is judged
  options_.context.gate_mahalanobis_squared = 1e9;  // one landmark per text, however the robot moved
  options_.online_lifelong_detections_per_landmark = 6;
  OnlineFusion lifelong(options_, matcher_, {}, {}, /*lifelong=*/true);
  Feed(&lifelong, 0, 30);
  const PoseGraph& graph = lifelong.graph();
  std::map<int, int> edges_per_landmark;
  for (const Se2XyEdge& e : graph.landmark_edges) ++edges_per_landmark[e.landmark_id];
  ASSERT_EQ(lifelong.Landmarks().size(), 2u);  // EXIT and AISLE 1
  int kept_aisle = 0;
  for (const auto& [id, count] : edges_per_landmark) kept_aisle = std::max(kept_aisle, count);
  EXPECT_EQ(kept_aisle, 6) << "29 readings of AISLE 1, 6 kept";
  // The first three readings (frames 1-3) are kept, and the three latest (27-29).
  std::vector<int> kept_at;
  for (const Se2XyEdge& e : graph.landmark_edges) {
    if (edges_per_landmark[e.landmark_id] == 6) kept_at.push_back(e.pose_id);
  }
  EXPECT_EQ(kept_at, (std::vector<int>{0, 1, 1, 13, 14, 14})) << "keyframes of the kept readings";
  // The covariance is that of the six kept, not of all 29 (about 29 / 6 times smaller).
  options_.online_lifelong_detections_per_landmark = 1000;
  updates_.clear();
  OnlineFusion keeping_all(options_, matcher_, {}, {}, /*lifelong=*/true);
  Feed(&keeping_all, 0, 30);
  auto aisle = [](const std::vector<mapping::ContextLandmark>& landmarks) {
    for (const mapping::ContextLandmark& landmark : landmarks) {
      if (landmark.text == "AISLE 1") return landmark;
    }
    return mapping::ContextLandmark{};
  };
  EXPECT_EQ(aisle(lifelong.Landmarks()).observations, 29);
  EXPECT_GT(aisle(lifelong.Landmarks()).covariance.trace(), 3.0 * aisle(keeping_all.Landmarks()).covariance.trace());
}

// A solver that fails every solve, as Ceres does when its solution is not usable.
class FailingSolver final : public GraphSolver {
 public:
  void AddPose(const Se2Vertex& pose, bool fixed) override { inner_.AddPose(pose, fixed); }
  void AddLandmark(const XyVertex& landmark) override { inner_.AddLandmark(landmark); }
  ConstraintId AddConstraint(const Se2Edge& edge) override { return inner_.AddConstraint(edge); }
  ConstraintId AddConstraint(const Se2XyEdge& edge) override { return inner_.AddConstraint(edge); }
  void ReplaceConstraint(ConstraintId id, const Se2Edge& edge) override { inner_.ReplaceConstraint(id, edge); }
  void RemoveConstraint(ConstraintId id) override { inner_.RemoveConstraint(id); }
  frontend::Result<OptimizationSummary> Solve(const GraphOptimizerOptions&) override {
    return frontend::InputError{"online graph", 0, "the solver's solution is not usable"};
  }
  std::vector<double> ChiSquared(const std::vector<ConstraintId>& ids) const override { return inner_.ChiSquared(ids); }
  PoseGraph& graph() override { return inner_.graph(); }
  const PoseGraph& graph() const override { return inner_.graph(); }

 private:
  CeresGraphSolver inner_;
};

TEST_F(OnlineFusionTest, AFailedSolveIsReported) {
  OnlineFusion fusion(options_, matcher_, {}, {}, false, std::make_unique<FailingSolver>());
  bool failed = false;
  for (int i = 0; i <= kSteps && !failed; ++i) {
    if (i % 2 == 0 || i == kSteps) updates_.push_back(filters_[i]);
    auto added = fusion.AddFrame(frames_[i], filters_[i], i % 2 == 0 || i == kSteps ? &updates_ : nullptr);
    if (!added) {
      failed = true;
      EXPECT_NE(added.error().ToString().find("not usable"), std::string::npos) << added.error().ToString();
    }
  }
  EXPECT_TRUE(failed) << "the first scheduled solve fails";
  EXPECT_EQ(fusion.solves(), 0u);
}

// A robot driving the same 8 m square three times inside a 10 m room, a filter update every
// second 0.5 m step, odometry and filter exact: after the first lap it only comes back to views
// it has seen.
class RevisitThinningTest : public ::testing::Test {
 protected:
  static constexpr int kLapSteps = 64;
  static constexpr int kLaps = 3;

  // The room's walls [-1, 9]² seen from 'pose': 90 beams over the full circle.
  static frontend::LaserScan RoomScan(const Pose2& pose) {
    frontend::LaserScan scan;
    scan.angle_min_rad = -M_PI;
    scan.angle_increment_rad = 2.0 * M_PI / 90.0;
    scan.range_max_m = 20.0;
    for (int b = 0; b < 90; ++b) {
      const double a = pose.theta_rad + scan.angle_min_rad + b * scan.angle_increment_rad;
      const double c = std::cos(a), s = std::sin(a);
      double range = scan.range_max_m;
      if (c > 1e-9) range = std::min(range, (9.0 - pose.x_m) / c);
      if (c < -1e-9) range = std::min(range, (-1.0 - pose.x_m) / c);
      if (s > 1e-9) range = std::min(range, (9.0 - pose.y_m) / s);
      if (s < -1e-9) range = std::min(range, (-1.0 - pose.y_m) / s);
      scan.ranges_m.push_back(static_cast<float>(range));
    }
    return scan;
  }

  // Feeds the laps; returns the number of keyframes of the first lap (those before its end).
  std::size_t Drive(OnlineFusion* fusion) {
    Pose2 pose(0.0, 0.0, 0.0);
    std::vector<Pose2> updates;
    std::size_t first_lap = 0;
    for (int i = 0; i <= kLaps * kLapSteps; ++i) {
      if (i > 0) pose = pose.Compose(Pose2(0.5, 0.0, i % 16 == 0 ? M_PI / 2 : 0.0));
      frontend::SensorFrame frame;
      frame.timestamp_s = i;
      frame.odometry.pose = pose;
      frame.scan = RoomScan(pose);
      frame.scan.timestamp_s = i;
      const bool update = i % 2 == 0;
      if (update) updates.push_back(pose);
      if (update && i < kLapSteps) ++first_lap;
      auto added = fusion->AddFrame(frame, pose, update ? &updates : nullptr);
      EXPECT_TRUE(added) << added.error().ToString();
    }
    return first_lap;
  }

  FusionOptions options_;
  mapping::ScanMatcher matcher_{mapping::ScanMatcherOptions{}};
};

TEST_F(RevisitThinningTest, KeyframesThatComeBackToSeenViewsKeepNoScanAndMakeNoSubmap) {
  OnlineFusion thinned(options_, matcher_, {}, {}, /*lifelong=*/true);
  const std::size_t first_lap = Drive(&thinned);
  const std::size_t keyframes = thinned.keyframe_frames().size();
  ASSERT_EQ(keyframes, static_cast<std::size_t>(kLaps * kLapSteps / 2 + 1));
  for (std::size_t k = 0; k < first_lap; ++k) EXPECT_NE(thinned.KeyframeScan(k), nullptr) << "lap 1, keyframe " << k;
  for (std::size_t k = first_lap; k < keyframes; ++k) EXPECT_EQ(thinned.KeyframeScan(k), nullptr) << "keyframe " << k;
  EXPECT_EQ(thinned.thinned_keyframes(), keyframes - first_lap);
  // Submaps of 20 keyframes: [0, 20] holds first-lap views only, [20, 40] twelve of twenty
  // (more than half: built), [40, 60] and [60, 80] none.
  EXPECT_EQ(thinned.submaps(), 2u);

  OnlineFusion keeping(options_, matcher_, {}, {});
  Drive(&keeping);
  EXPECT_EQ(keeping.thinned_keyframes(), 0u);
  for (std::size_t k = 0; k < keyframes; ++k) EXPECT_NE(keeping.KeyframeScan(k), nullptr);
  EXPECT_EQ(keeping.submaps(), 4u);
  // The graph still holds every keyframe, where it is.
  EXPECT_EQ(thinned.KeyframeTrajectory().size(), keyframes);
  EXPECT_LT(Distance(thinned.CorrectedPose(), Pose2(0.0, 0.0, 0.0)), 0.02);
  EXPECT_LT(Distance(keeping.CorrectedPose(), Pose2(0.0, 0.0, 0.0)), 0.02);
}

}  // namespace
}  // namespace contextslam::backend
