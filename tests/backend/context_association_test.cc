#include "backend/context_association.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

const Eigen::Matrix2d kDetection = 0.01 * Eigen::Matrix2d::Identity();  // σ = 0.1 m

TEST(ContextAssociationTest, TwoSignsWithTheSameTextStayTwoLandmarks) {
  ContextAssociationOptions options;
  ContextAssociator associator(options);
  PoseGraph graph;
  EXPECT_TRUE(associator.Associate("PASTA", {0.0, 0.0}, kDetection, 0.0, 100, &graph).new_landmark);
  // 3 m away, seen 1 m of travel later: far outside the gate of the first.
  EXPECT_TRUE(associator.Associate("PASTA", {3.0, 0.0}, kDetection, 1.0, 101, &graph).new_landmark);
  ASSERT_EQ(graph.landmarks.size(), 2u);
  EXPECT_EQ(graph.landmarks[1].id, 101);
  // A detection near the second goes to the second, not the first.
  const Association a = associator.Associate("PASTA", {2.9, 0.1}, kDetection, 2.0, 102, &graph);
  EXPECT_FALSE(a.new_landmark);
  EXPECT_EQ(a.track, 1u);
  EXPECT_FALSE(a.loop_closure);
  EXPECT_EQ(associator.tracks()[1].observations, 2);
  // Until a solve moves it, the landmark is the mean of its two detections.
  EXPECT_NEAR(graph.landmarks[1].x_m, 2.95, 1e-12);
  EXPECT_NEAR(graph.landmarks[1].y_m, 0.05, 1e-12);
  // Another text at the same place is another landmark.
  EXPECT_TRUE(associator.Associate("RICE", {2.9, 0.1}, kDetection, 2.0, 102, &graph).new_landmark);
}

TEST(ContextAssociationTest, ASignReReadAfterAnExcursionClosesTheLoopDespiteTheDrift) {
  ContextAssociationOptions options;  // 0.02 m of drift per metre, loops from 10 m
  ContextAssociator associator(options);
  PoseGraph graph;
  associator.Associate("EXIT", {0.0, 0.0}, kDetection, 0.0, 100, &graph);
  // 40 m later the estimate has drifted 0.6 m: d² = 0.36 / (0.01 · 2 + 0.8²) ≈ 0.55, in the gate.
  const Association a = associator.Associate("EXIT", {0.6, 0.0}, kDetection, 40.0, 101, &graph);
  EXPECT_FALSE(a.new_landmark);
  EXPECT_TRUE(a.loop_closure);
  EXPECT_NEAR(a.mahalanobis_squared, 0.36 / (0.02 + 0.64), 1e-9);
  // Without drift in the gate the same detection would start a new landmark.
  options.drift_per_m = 0.0;
  ContextAssociator rigid(options);
  PoseGraph other;
  rigid.Associate("EXIT", {0.0, 0.0}, kDetection, 0.0, 100, &other);
  EXPECT_TRUE(rigid.Associate("EXIT", {0.6, 0.0}, kDetection, 40.0, 101, &other).new_landmark);
}

// With a minimum separation, a reading the gates refuse near a landmark of its text is dropped
// instead of copying the sign; one farther away is still a second sign.
TEST(ContextAssociationTest, AMinimumSeparationDropsAReadingNearItsTextInsteadOfCopyingTheSign) {
  ContextAssociationOptions options;
  options.drift_per_m = 0.0;
  options.new_landmark_min_separation_m = 1.0;
  ContextAssociator associator(options);
  PoseGraph graph;
  ASSERT_TRUE(associator.Associate("EXIT", {0.0, 0.0}, kDetection, 0.0, 100, &graph).new_landmark);
  const Association near = associator.Associate("EXIT", {0.6, 0.0}, kDetection, 1.0, 101, &graph);
  EXPECT_TRUE(near.dropped) << "0.6 m off with σ = 0.1 m: outside the gate, inside the separation";
  EXPECT_FALSE(near.new_landmark);
  EXPECT_EQ(associator.tracks().size(), 1u);
  EXPECT_EQ(graph.landmarks.size(), 1u);
  EXPECT_EQ(associator.tracks()[0].observations, 1) << "a dropped reading is not an observation";
  EXPECT_TRUE(associator.Associate("EXIT", {1.5, 0.0}, kDetection, 2.0, 101, &graph).new_landmark);
  EXPECT_TRUE(associator.Associate("RICE", {0.6, 0.0}, kDetection, 3.0, 102, &graph).new_landmark)
      << "another text is never dropped";
  // Without it (the default), the reading 0.6 m off is a second EXIT.
  ContextAssociator plain(ContextAssociationOptions{});
  PoseGraph other;
  plain.Associate("EXIT", {0.0, 0.0}, kDetection, 0.0, 100, &other);
  EXPECT_TRUE(plain.Associate("EXIT", {0.6, 0.0}, kDetection, 1.0, 101, &other).new_landmark);
}

}  // namespace
}  // namespace contextslam::backend
