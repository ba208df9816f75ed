#include "mapping/context_map.h"

#include <cmath>

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

using frontend::ContextObservation;
using frontend::Pose2;

// A detection of 'text' at (x, y) in the robot frame, 2.7 m up (the height is ignored).
ContextObservation Seen(const std::string& text, double x, double y) {
  ContextObservation o;
  o.text = text;
  o.position_m = Eigen::Vector3d(x, y, 2.7);
  return o;
}

// Two "PASTA" signs seen from the origin facing +x: one 2 m ahead and 1 m to the left, one
// 2 m ahead and 1 m to the right. Each starts with a covariance of ~(0.05 m)² in range and
// (0.05 rad · 2.24 m ≈ 0.11 m)² across, so they are ~9 standard deviations apart.
class ContextMapTest : public ::testing::Test {
 protected:
  ContextMapTest() { map_.Update({Seen("PASTA", 2.0, 1.0), Seen("PASTA", 2.0, -1.0)}, origin_, options_); }

  std::optional<std::size_t> Associate(const std::string& text, double x, double y, const Pose2& pose) const {
    return map_.Associate(text, ToRangeBearing(Eigen::Vector3d(x, y, 2.7)), pose, options_);
  }

  ContextMapOptions options_;
  Pose2 origin_{0.0, 0.0, 0.0};
  ContextMap map_;
};

TEST_F(ContextMapTest, UpdateStartsOneLandmarkPerDetectionWhenTheMapIsEmpty) {
  ASSERT_EQ(map_.landmarks().size(), 2u);
  EXPECT_EQ(map_.landmarks()[0].text, "PASTA");
  EXPECT_EQ(map_.landmarks()[1].text, "PASTA");
  EXPECT_NEAR((map_.landmarks()[0].mean_m - Eigen::Vector2d(2.0, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((map_.landmarks()[1].mean_m - Eigen::Vector2d(2.0, -1.0)).norm(), 0.0, 1e-12);
}

TEST_F(ContextMapTest, AssociatesWithTheNearerOfTwoSameTextLandmarksByMahalanobisDistance) {
  EXPECT_EQ(Associate("PASTA", 2.05, 0.95, origin_), std::optional<std::size_t>(0));
  EXPECT_EQ(Associate("PASTA", 1.97, -1.04, origin_), std::optional<std::size_t>(1));
  // From another pose (the robot moved 1 m forward and turned left 0.3 rad), the sign at
  // world (2, −1) is at robot-frame Between((1, 0, 0.3), (2, −1)).
  const Pose2 moved(1.0, 0.0, 0.3);
  const Eigen::Vector2d right = moved.Inverse().TransformPoint({2.0, -1.0});
  EXPECT_EQ(Associate("PASTA", right.x(), right.y(), moved), std::optional<std::size_t>(1));

  // Mahalanobis, not Euclidean. Landmark 0 at (2, 1) is made very uncertain (started with
  // σr = 2 m, σb = 1 rad), landmark 1 at (2, −1) is the sharp one. A detection 0.15 m beyond
  // landmark 1 along its ray is 0.15 m from it but ~2.1 m from landmark 0. Against landmark 1,
  // y = (0.15, 0) and Q_rr = 2·0.05² + 1e-6, so d² ≈ 0.0225 / 0.005 = 4.5. Against landmark 0,
  // y ≈ (0.15, −0.93) and Q ≈ JΣJᵀ ≈ diag(4, 1), so d² ≈ 0.9. Both pass the 9.21 gate; the
  // smaller d² is landmark 0's.
  // (Built with a zero gate, so that the second does not join the wide first one.)
  ContextMapOptions sharp = options_;
  sharp.gate_mahalanobis_squared = 0.0;
  ContextMapOptions loose = sharp;
  loose.noise.sigma_range_m = 2.0;
  loose.noise.sigma_bearing_rad = 1.0;
  ContextMap mixed;
  mixed.Update({Seen("PASTA", 2.0, 1.0)}, origin_, loose);
  mixed.Update({Seen("PASTA", 2.0, -1.0)}, origin_, sharp);
  ASSERT_EQ(mixed.landmarks().size(), 2u);
  const Eigen::Vector3d beyond = Eigen::Vector3d(2.0, -1.0, 2.7) * (1.0 + 0.15 / std::sqrt(5.0));
  const RangeBearing measured = ToRangeBearing(beyond);
  EXPECT_NEAR(mixed.landmarks()[1].MahalanobisSquared(measured, origin_, options_.noise), 4.5, 0.01);
  EXPECT_LT(mixed.landmarks()[0].MahalanobisSquared(measured, origin_, options_.noise), 1.5);
  EXPECT_EQ(mixed.Associate("PASTA", measured, origin_, options_), std::optional<std::size_t>(0));
}

TEST_F(ContextMapTest, StartsAThirdLandmarkWhenADetectionIsFarFromBoth) {
  // 1.5 m behind both: dozens of standard deviations from either, outside the χ² gate.
  EXPECT_EQ(Associate("PASTA", 0.5, 0.0, origin_), std::nullopt);
  map_.Update({Seen("PASTA", 0.5, 0.0)}, origin_, options_);
  ASSERT_EQ(map_.landmarks().size(), 3u);  // non-unique texts are allowed
  EXPECT_EQ(map_.landmarks()[2].text, "PASTA");
  EXPECT_EQ(map_.landmarks()[2].observations, 1);
  EXPECT_NEAR((map_.landmarks()[2].mean_m - Eigen::Vector2d(0.5, 0.0)).norm(), 0.0, 1e-12);
  // The first two are untouched.
  EXPECT_EQ(map_.landmarks()[0].observations, 1);
  EXPECT_EQ(map_.landmarks()[1].observations, 1);
}

// Out of the gate but 0.3 m from a sign of its text (about 4 standard deviations in range): the pose
// is off, and the sign is not mapped twice. With the separation off it is.
TEST_F(ContextMapTest, ADetectionOutOfTheGateButNearASignOfItsTextStartsNoLandmark) {
  EXPECT_EQ(Associate("PASTA", 2.3, 1.0, origin_), std::nullopt);
  map_.Update({Seen("PASTA", 2.3, 1.0)}, origin_, options_);
  ASSERT_EQ(map_.landmarks().size(), 2u);
  EXPECT_EQ(map_.landmarks()[0].observations, 1);  // nor is the sign moved
  EXPECT_NEAR((map_.landmarks()[0].mean_m - Eigen::Vector2d(2.0, 1.0)).norm(), 0.0, 1e-12);
  ContextMapOptions twice = options_;
  twice.min_same_text_separation_m = 0.0;
  map_.Update({Seen("PASTA", 2.3, 1.0)}, origin_, twice);
  EXPECT_EQ(map_.landmarks().size(), 3u);
}

TEST_F(ContextMapTest, UpdateRefinesTheAssociatedLandmarkOnly) {
  map_.Update({Seen("PASTA", 2.02, -0.98)}, origin_, options_);
  ASSERT_EQ(map_.landmarks().size(), 2u);
  EXPECT_EQ(map_.landmarks()[0].observations, 1);
  EXPECT_EQ(map_.landmarks()[1].observations, 2);
  // Pulled towards the detection, by less than the 0.028 m between them.
  const Eigen::Vector2d moved = map_.landmarks()[1].mean_m - Eigen::Vector2d(2.0, -1.0);
  EXPECT_GT(moved.x(), 0.0);
  EXPECT_GT(moved.y(), 0.0);
  EXPECT_LT(moved.norm(), std::hypot(0.02, 0.02));
}

TEST_F(ContextMapTest, NeverAssociatesADetectionWithADifferentText) {
  // Exactly on landmark 0, but the text is "RICE".
  EXPECT_EQ(Associate("RICE", 2.0, 1.0, origin_), std::nullopt);
  EXPECT_EQ(Associate("pasta", 2.0, 1.0, origin_), std::nullopt);  // texts compare exactly
  map_.Update({Seen("RICE", 2.0, 1.0)}, origin_, options_);
  ASSERT_EQ(map_.landmarks().size(), 3u);
  EXPECT_EQ(map_.landmarks()[2].text, "RICE");
  EXPECT_EQ(map_.landmarks()[0].observations, 1);
}

TEST_F(ContextMapTest, LogLikelihoodUsesTheNewLandmarkConstantForUnmatchedDetections) {
  ContextMapOptions options = options_;
  options.new_landmark_log_likelihood = -3.7;  // not the default, so a hard-coded one fails
  // One unmatched by text, one unmatched by distance: 2 × −3.7.
  EXPECT_NEAR(map_.LogLikelihood({Seen("RICE", 2.0, 1.0), Seen("PASTA", 0.5, 0.0)}, origin_, options), -7.4, 1e-12);
  EXPECT_EQ(map_.LogLikelihood({}, origin_, options), 0.0);

  // A detection exactly on landmark 1 (initialised at range √5, bearing b = −atan(1/2)):
  //   Σ = G R Gᵀ + 1e-6 I, J = G⁻¹, so Q = JΣJᵀ + R = 2R + 1e-6 J Jᵀ, with
  //   J Jᵀ = diag(1, 1/r²) for J = [u; v/r] (u, v orthonormal rows). y = 0, hence
  //   log N(0; 0, Q) = −log(2π) − ½ log det Q,  det Q = (2σr² + 1e-6)(2σb² + 1e-6/r²).
  const double r2 = 5.0, sr2 = 0.05 * 0.05, sb2 = 0.05 * 0.05;
  const double det_q = (2.0 * sr2 + 1e-6) * (2.0 * sb2 + 1e-6 / r2);
  const double on_landmark = -std::log(2.0 * M_PI) - 0.5 * std::log(det_q);
  EXPECT_NEAR(map_.LogLikelihood({Seen("PASTA", 2.0, -1.0)}, origin_, options), on_landmark, 1e-9);
  // A matched and an unmatched detection add up.
  EXPECT_NEAR(map_.LogLikelihood({Seen("PASTA", 2.0, -1.0), Seen("TEA", 1.0, 0.0)}, origin_, options),
              on_landmark - 3.7, 1e-9);
  // Matched but off by 0.05 m in range (y = (0.05, 0)): lower by ½ · 0.05² / Q_rr.
  const Eigen::Vector3d farther = Eigen::Vector3d(2.0, -1.0, 2.7) * (1.0 + 0.05 / std::sqrt(r2));
  EXPECT_NEAR(map_.LogLikelihood({Seen("PASTA", farther.x(), farther.y())}, origin_, options),
              on_landmark - 0.5 * 0.05 * 0.05 / (2.0 * sr2 + 1e-6), 1e-9);
}

TEST_F(ContextMapTest, AKnownTextOutsideTheGateCountsAgainstThePoseWhenItIsLikelyTheSameSign) {
  ContextMapOptions options = options_;
  options.new_landmark_log_likelihood = -3.7;
  // "PASTA" 0.5 m ahead: outside both landmarks' gates (they are 2.24 m away).
  const std::vector<ContextObservation> off = {Seen("PASTA", 0.5, 0.0)};
  EXPECT_NEAR(map_.LogLikelihood(off, origin_, options), -3.7, 1e-12) << "probability 0: a new landmark";
  options.same_landmark_probability = 0.9;
  // Far outside the gate the same-landmark density vanishes: what is left is the 10 % that it is
  // another sign.
  EXPECT_NEAR(map_.LogLikelihood(off, origin_, options), std::log(0.1) - 3.7, 1e-6);
  // Just outside the gate the mixture is the same-landmark density, mostly: between the two.
  ContextMap one;
  one.Update({Seen("RICE", 2.0, 0.0)}, origin_, options);
  const double gate_edge_range = 2.0 + 0.05 * std::sqrt(2.0) * 3.2;  // d² ≈ 10.2 along the range
  const std::vector<ContextObservation> edge = {Seen("RICE", gate_edge_range, 0.0)};
  ContextMapOptions wide = options;
  wide.gate_mahalanobis_squared = 100.0;  // the same detection inside a wider gate
  const double inside = one.LogLikelihood(edge, origin_, wide);
  const double mixture = one.LogLikelihood(edge, origin_, options);
  EXPECT_NEAR(mixture, std::log(0.9 * std::exp(inside) + 0.1 * std::exp(-3.7)), 1e-9);
  EXPECT_GT(mixture, std::log(0.1) - 3.7);
  // A text the particle does not map is unaffected.
  EXPECT_NEAR(map_.LogLikelihood({Seen("TEA", 0.5, 0.0)}, origin_, options), -3.7, 1e-12);
  // The update still starts a new landmark: the mixture changes the weight, not the map.
  map_.Update(off, origin_, options);
  EXPECT_EQ(map_.landmarks().size(), 3u);
}

}  // namespace
}  // namespace contextslam::mapping
