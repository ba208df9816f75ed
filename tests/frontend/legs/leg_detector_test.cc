#include "frontend/legs/leg_detector.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "frontend/legs/default_model.h"
#include "tests/frontend/legs/synthetic_scan.h"

namespace contextslam::frontend::legs {
namespace {

using testing::CastScan;
using ::testing::HasSubstr;

const std::string kShippedModel = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/models/legs.yml";

TEST(LegModelTest, TheShippedModelIsTheDefaultAndLoads) {
  EXPECT_EQ(std::filesystem::canonical(DefaultLegModelPath()), std::filesystem::canonical(kShippedModel));
  auto model = LoadLegModel("");
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_GT(model.value()->trees(), 0);
  EXPECT_LT(std::filesystem::file_size(kShippedModel), 5u << 20);  // a few MB at most
}

TEST(LegDetectorTest, TheShippedModelCallsALegPairLegsAndAWallNot) {
  auto model = LoadLegModel(kShippedModel);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  const LegDetector detector(*model.value());
  // A person 1.8 m ahead (legs 0.3 m apart), a wall 4 m ahead and a side wall 1 m to the right.
  const LaserScan scan =
      CastScan({{{4.0, -0.5}, {4.0, 3.0}}, {{0.5, -1.0}, {4.0, -1.0}}}, {{{1.8, 0.15}, 0.06}, {{1.8, -0.15}, 0.06}});
  const LegDetections d = detector.Detect(scan);
  int legs = 0, others = 0;
  for (const LegCandidate& c : d.candidates) {
    const bool is_leg = c.cluster.Centroid().x() < 2.0 && std::abs(c.cluster.Centroid().y()) < 0.3;
    if (is_leg) {
      ++legs;
      EXPECT_GE(c.confidence, detector.options().threshold) << c.cluster.Centroid().transpose();
    } else {
      ++others;
      EXPECT_LT(c.confidence, detector.options().threshold) << c.cluster.Centroid().transpose();
    }
  }
  EXPECT_EQ(legs, 2);
  EXPECT_GE(others, 2);
  ASSERT_EQ(d.people.size(), 1u);
  EXPECT_NEAR(d.people[0].center_m.x(), 1.8, 0.05);
  EXPECT_NEAR(d.people[0].center_m.y(), 0.0, 0.05);
  EXPECT_EQ(d.people[0].legs.size(), 2u);
}

TEST(LegModelTest, AMissingModelIsAClearError) {
  auto model = LegClassifier::Load("/nonexistent/legs.yml");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().file, "/nonexistent/legs.yml");
  EXPECT_THAT(model.error().reason, HasSubstr("not found"));
}

TEST(LegModelTest, ACorruptModelIsAClearError) {
  const auto dir = std::filesystem::temp_directory_path() / "contextslam_legs_model_test";
  std::filesystem::create_directories(dir);
  const std::string garbage = (dir / "garbage.yml").string();
  std::ofstream(garbage) << "%YAML:1.0\n---\nopencv_ml_rtrees: [1, 2\n";
  auto model = LegClassifier::Load(garbage);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().file, garbage);
  EXPECT_THAT(model.error().reason, HasSubstr("leg model"));

  const std::string other = (dir / "other.yml").string();
  std::ofstream(other) << "%YAML:1.0\n---\nsomething: {a: 1}\n";
  model = LegClassifier::Load(other);
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.error().reason, HasSubstr("not a valid leg model"));

  // A model cut short (a file truncated by a full disk).
  const std::string text = [] {
    std::ifstream in(kShippedModel);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const std::string truncated = (dir / "truncated.yml").string();
  std::ofstream(truncated) << text.substr(0, text.size() / 2);
  model = LegClassifier::Load(truncated);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().file, truncated);
  std::filesystem::remove_all(dir);
}

TEST(StaticWeightsTest, LegBeamsFallBelowTheDropWeightLowestAtTheCentre) {
  LaserScan scan = CastScan({{{4.0, -3.0}, {4.0, 3.0}}}, {{{1.5, 0.0}, 0.1}});
  LegDetections d;
  for (ScanCluster& c : ClusterScan(scan)) {
    LegCandidate candidate;
    candidate.confidence = c.Centroid().x() < 2.0 ? 0.8 : 0.1;
    candidate.cluster = std::move(c);
    d.candidates.push_back(std::move(candidate));
  }
  const std::vector<float> w = StaticWeights(scan, d, 0.5, 0.5);
  const ScanCluster& leg = d.candidates[1].cluster;
  const std::size_t centre = (leg.first_beam + leg.last_beam) / 2;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (i >= leg.first_beam && i <= leg.last_beam) {
      EXPECT_LT(w[i], 0.5f);
      EXPECT_GE(w[i], w[centre]);
    } else {
      EXPECT_EQ(w[i], 1.0f);
    }
  }
  EXPECT_LT(w[centre], w[leg.first_beam]);
  EXPECT_NEAR(w[centre], 0.5 * (1.0 - 0.8), 0.05);
}

TEST(PairBoostTest, APartnerLegRaisesConfidenceAndAFarOneNot) {
  LegDetectorOptions options;
  std::vector<LegCandidate> c(3);
  c[0].center_m = {2.0, 0.0};
  c[0].probability = 0.4;
  c[1].center_m = {2.0, 0.3};
  c[1].probability = 0.8;
  c[2].center_m = {5.0, 0.0};
  c[2].probability = 0.4;
  BoostPairs(options, &c);
  EXPECT_NEAR(c[0].confidence, 1.0 - 0.6 * (1.0 - 0.5 * 0.8), 1e-9);
  EXPECT_GT(c[1].confidence, 0.8);
  EXPECT_DOUBLE_EQ(c[2].confidence, 0.4);
}

}  // namespace
}  // namespace contextslam::frontend::legs
