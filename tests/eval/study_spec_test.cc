#include "eval/study_spec.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "eval/study_trials.h"
#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

using ::testing::HasSubstr;

// A folder with the tiny world (tiny.yaml) and a GMapping-like profile (profile.yaml).
std::filesystem::path StudyFolder(const std::string& test) {
  const auto dir = testing::MakeTempDir("study_spec_" + test);
  testing::WriteTinyPgm(dir);
  std::ofstream(dir / "tiny.yaml") << testing::TinyWorldYaml();
  std::ofstream(dir / "profile.yaml") << "rbpf:\n  match_between_updates: false\n";
  return dir;
}

frontend::Result<StudySpec> Parse(const std::string& test, const std::string& yaml) {
  const auto dir = StudyFolder(test);
  return ParseStudy(yaml, "study.yaml", dir.string());
}

const char* kValid =
    "version: 1\n"
    "worlds:\n"
    "  - {file: tiny.yaml, seed: 11}\n"
    "context_noise: {values: [0.005, 0.015, 0.025, 0.035, 0.045], design: star}\n"
    "false_rates: [0.0, 0.1]\n"
    "people: [true, false]\n"
    "repeats: 3\n"
    "map_seed: 5\n"
    "variants:\n"
    "  gmapping: {method: rbpf, config: profile.yaml}\n"
    "  fused-laser: {method: fused, set: {backend.context_closures: false, rbpf.particles: 7}}\n";

TEST(StudySpecTest, ReadsWorldsFactorsAndVariants) {
  auto spec = Parse("valid", kValid);
  ASSERT_TRUE(spec) << spec.error().ToString();
  const StudySpec& s = spec.value();
  ASSERT_EQ(s.worlds.size(), 1u);
  EXPECT_EQ(s.worlds[0].world.name, "tiny");
  EXPECT_EQ(s.worlds[0].routes, std::vector<int>{0});  // all of the world's routes by default
  EXPECT_EQ(s.worlds[0].seed, 11u);
  EXPECT_EQ(s.context_noise.size(), 13u);  // the paper's 13 settings of its five values
  EXPECT_EQ(s.false_rates, (std::vector<double>{0.0, 0.1}));
  EXPECT_TRUE(s.misread_rates.empty());  // the world's own
  EXPECT_EQ(s.people, (std::vector<bool>{true, false}));
  EXPECT_EQ(s.repeats, 3);
  EXPECT_EQ(s.map_seed, 5u);
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].name, "gmapping");
  EXPECT_EQ(s.variants[0].method, pipeline::Method::kRbpf);
  EXPECT_FALSE(s.variants[0].config.rbpf.match_between_updates);
  EXPECT_EQ(s.variants[1].method, pipeline::Method::kFused);
  EXPECT_FALSE(s.variants[1].config.backend.context_closures);
  EXPECT_EQ(s.variants[1].config.rbpf.particles, 7);
  EXPECT_TRUE(s.variants[1].config.rbpf.match_between_updates);  // untouched: the default
}

TEST(StudySpecTest, NoiseDesignsHaveTheirSizesAndSettings) {
  const std::vector<double> values = {1, 2, 3, 4, 5};
  EXPECT_EQ(NoiseDesign("diagonal", values).value().size(), 5u);
  EXPECT_EQ(NoiseDesign("cross", values).value().size(), 9u);
  EXPECT_EQ(NoiseDesign("star", values).value().size(), 13u);
  EXPECT_EQ(NoiseDesign("grid", values).value().size(), 25u);
  EXPECT_FALSE(NoiseDesign("spiral", values));
  // The cross goes through the middle value: every setting has sigma_r or sigma_theta = 3.
  const auto cross = NoiseDesign("cross", values).value();
  for (const ContextNoise& n : cross) {
    EXPECT_TRUE(n.sigma_r_m == 3 || n.sigma_theta_rad == 3) << n.sigma_r_m << " " << n.sigma_theta_rad;
  }
  // The star adds the diagonal: (1, 1) and (5, 5) are in, (1, 5) is not.
  const auto star = NoiseDesign("star", values).value();
  const auto has = [&](double r, double t) {
    return std::any_of(star.begin(), star.end(),
                       [&](const ContextNoise& n) { return n.sigma_r_m == r && n.sigma_theta_rad == t; });
  };
  EXPECT_TRUE(has(1, 1));
  EXPECT_TRUE(has(5, 5));
  EXPECT_TRUE(has(1, 3));
  EXPECT_FALSE(has(1, 5));
}

TEST(StudySpecTest, ExpandsTrialsWithPairedSeedsAndUniqueKeys) {
  auto spec = Parse("expand", kValid);
  ASSERT_TRUE(spec) << spec.error().ToString();
  const std::vector<StudyTrial> trials = ExpandTrials(spec.value());
  ASSERT_EQ(trials.size(), 1u * 13 * 2 * 1 * 2 * 3);
  std::set<std::string> keys;
  for (const StudyTrial& t : trials) {
    EXPECT_TRUE(keys.insert(t.key).second) << t.key;
    // The simulation seed depends on route and repeat only, so the factors are paired.
    EXPECT_EQ(t.simulation_seed, 11u + t.route + 1000u * t.repeat);
    EXPECT_EQ(t.map_seed, 5u + t.repeat);
    EXPECT_EQ(t.misread_rate, 0.0);  // the tiny world's own
  }
  EXPECT_EQ(trials[0].index, 0u);
  EXPECT_EQ(trials.back().index, trials.size() - 1);
  // A trial's world carries its factors; without people, none are left.
  const StudyTrial& empty = *std::find_if(trials.begin(), trials.end(), [](const StudyTrial& t) { return !t.people; });
  const World world = TrialWorld(spec.value(), empty);
  EXPECT_TRUE(world.people.empty());
  EXPECT_EQ(world.random_people.count, 0);
  EXPECT_EQ(world.sensors.context.sigma_r_m, empty.noise.sigma_r_m);
  EXPECT_EQ(world.sensors.context.false_rate, empty.false_rate);
}

TEST(StudySpecTest, ShardsSplitTheTrialsRoundRobin) {
  EXPECT_FALSE(ParseShard("0/3"));
  EXPECT_FALSE(ParseShard("4/3"));
  EXPECT_FALSE(ParseShard("1/0"));
  EXPECT_FALSE(ParseShard("1-3"));
  EXPECT_FALSE(ParseShard("1/3x"));
  auto spec = Parse("shards", kValid);
  ASSERT_TRUE(spec);
  const auto trials = ExpandTrials(spec.value());
  std::size_t total = 0;
  for (int i = 1; i <= 3; ++i) {
    const Shard shard = *ParseShard(std::to_string(i) + "/3");
    std::size_t count = 0;
    for (const StudyTrial& t : trials) count += shard.Contains(t) ? 1 : 0;
    EXPECT_NEAR(static_cast<double>(count), trials.size() / 3.0, 1.0);
    total += count;
  }
  EXPECT_EQ(total, trials.size());  // every trial in exactly one shard
}

TEST(StudySpecTest, RejectsInvalidFilesNamingTheKeyAndLine) {
  struct Case {
    std::string yaml;
    std::size_t line;
    std::string message;
  };
  const std::string head = "version: 1\nworlds:\n  - {file: tiny.yaml}\n";
  const std::vector<Case> cases = {
      {head + "variants:\n  rbpf: {method: rbpf, sett: {a: 1}}\n", 5, "unknown key 'sett' in 'variants.rbpf'"},
      {head + "variants:\n  rbpf: {method: gmapping}\n", 5, "'variants.rbpf.method' must be one of"},
      {head + "variants:\n  rbpf: {method: rbpf, set: {rbpf.particle: 3}}\n", 5,
       "unknown configuration key 'rbpf.particle'"},
      {head + "variants:\n  rbpf: {method: rbpf, set: {rbpf.particles: many}}\n", 5, "wrong type"},
      {head + "variants:\n  rbpf: {method: rbpf, set: {rbpf.particles: 0}}\n", 5, "rbpf.particles"},
      {head + "repeats: 0\nvariants:\n  rbpf: {method: rbpf}\n", 4, "'repeats' must be an integer in 1.."},
      {head + "false_rates: [0.1, 2]\nvariants:\n  rbpf: {method: rbpf}\n", 4, "'false_rates[1]' must be in [0, 1]"},
      {head + "context_noise: {values: [0.1], design: spiral}\nvariants:\n  rbpf: {method: rbpf}\n", 4,
       "unknown design 'spiral'"},
      {head + "variants:\n  rbpf: {method: rbpf}\n  rbpf: {method: fused}\n", 6, "given twice"},
      {head + "wolds: []\nvariants:\n  rbpf: {method: rbpf}\n", 4, "unknown key 'wolds'"},
      {"version: 1\nworlds:\n  - {file: tiny.yaml, routes: [3]}\nvariants:\n  rbpf: {method: rbpf}\n", 3,
       "'worlds[0].routes[0]' must be in [0, 0]"},
      {"version: 1\nworlds:\n  - {file: none.yaml}\nvariants:\n  rbpf: {method: rbpf}\n", 3, "worlds[0].file"},
      {"version: 1\nlogs:\n  - {file: none.clf, relations: none.relations}\nvariants:\n  rbpf: {method: rbpf}\n", 3,
       "'logs[0].file': no file"},
      {"version: 2\nworlds: []\nvariants:\n  rbpf: {method: rbpf}\n", 1, "'version' must be 1"},
      {head, 1, "missing key 'variants'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    auto spec = Parse("invalid" + std::to_string(i), cases[i].yaml);
    ASSERT_FALSE(spec) << cases[i].yaml;
    EXPECT_EQ(spec.error().file, "study.yaml");
    EXPECT_EQ(spec.error().line, cases[i].line) << spec.error().ToString();
    EXPECT_THAT(spec.error().reason, HasSubstr(cases[i].message)) << spec.error().ToString();
  }
}

TEST(StudySpecTest, SkipsAnOptionalLogThatIsAbsent) {
  auto spec = Parse("optional_log",
                    "version: 1\nlogs:\n  - {file: none.clf.gz, relations: none.relations, optional: true}\n"
                    "variants:\n  rbpf: {method: rbpf}\n");
  ASSERT_TRUE(spec) << spec.error().ToString();
  EXPECT_TRUE(spec.value().logs.empty());
  ASSERT_EQ(spec.value().skipped_logs.size(), 1u);
  EXPECT_THAT(spec.value().skipped_logs[0], HasSubstr("none"));
}

TEST(StudySpecTest, ShippedStudiesLoad) {
  for (const char* name : {"quick", "paper-5.1", "real-logs", "context-faults", "legs"}) {
    auto spec = LoadStudy(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/studies/" + name + ".yaml");
    ASSERT_TRUE(spec) << spec.error().ToString();
    EXPECT_GE(spec.value().variants.size(), 4u) << name;
  }
  auto paper = LoadStudy(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/studies/paper-5.1.yaml");
  ASSERT_TRUE(paper);
  EXPECT_EQ(ExpandTrials(paper.value()).size(), 624u);  // 4 worlds x 4 routes x 13 noise settings x 3 repeats
  EXPECT_EQ(paper.value().variants.size(), 6u);
}

}  // namespace
}  // namespace contextslam::eval
