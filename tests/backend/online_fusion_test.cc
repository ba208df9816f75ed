#include "backend/online_fusion.h"

#include <cmath>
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
      auto added = fusion->AddFrame(filters_[i], i % 2 == 0 || i == kSteps ? &updates_ : nullptr);
      ASSERT_TRUE(added) << added.error().ToString();
    }
  }

  std::vector<frontend::SensorFrame> frames_;
  std::vector<Pose2> truths_, filters_, updates_;
  FusionOptions options_;
  mapping::ScanMatcher matcher_{mapping::ScanMatcherOptions{}};
};

TEST_F(OnlineFusionTest, ARereadSignCorrectsTheLatestPoseAtOnce) {
  OnlineFusion fusion(options_, matcher_, {}, {}, &frames_);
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

TEST_F(OnlineFusionTest, FollowsTheBestParticleWhenItChanges) {
  OnlineFusion fusion(options_, matcher_, {}, {}, &frames_);
  Feed(&fusion, 0, 20);
  // A new best particle: its past poses differ from the old one's by a turn at the start.
  const Pose2 turn(0.0, 0.0, 0.05);
  for (std::size_t k = 1; k < updates_.size(); ++k) updates_[k] = turn.Compose(updates_[k]);
  const Pose2 next = turn.Compose(filters_[20]);
  updates_.push_back(next);
  ASSERT_TRUE(fusion.AddFrame(next, &updates_));
  EXPECT_EQ(fusion.rebuilt_edges(), 9u) << "every edge between the ten keyframes so far touches a moved one";
  // Without a loop closure the graph is the new particle's chain at once.
  EXPECT_LT(Distance(fusion.CorrectedPose(), next), 1e-9);
  EXPECT_GT(Distance(next, filters_[20]), 0.3) << "the new chain is elsewhere";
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
  OnlineFusion fusion(options_, matcher_, {}, {}, &frames_, std::make_unique<FailingSolver>());
  bool failed = false;
  for (int i = 0; i <= kSteps && !failed; ++i) {
    if (i % 2 == 0 || i == kSteps) updates_.push_back(filters_[i]);
    auto added = fusion.AddFrame(filters_[i], i % 2 == 0 || i == kSteps ? &updates_ : nullptr);
    if (!added) {
      failed = true;
      EXPECT_NE(added.error().ToString().find("not usable"), std::string::npos) << added.error().ToString();
    }
  }
  EXPECT_TRUE(failed) << "the first scheduled solve fails";
  EXPECT_EQ(fusion.solves(), 0u);
}

}  // namespace
}  // namespace contextslam::backend
