#include "eval/search_table.h"

#include <filesystem>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::eval {
namespace {

using ::testing::HasSubstr;

const std::string kTables = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/search/";

TEST(SearchTable, TableOneHasEveryCombinationOfThreeAndFourTwiceForEachStrategy) {
  auto spec = LoadSearchTable(kTables + "table1.yaml");
  ASSERT_TRUE(spec.ok()) << spec.error().ToString();
  EXPECT_TRUE(std::filesystem::exists(spec.value().world_path)) << spec.value().world_path;
  EXPECT_TRUE(std::filesystem::exists(spec.value().people_world_path)) << spec.value().people_world_path;
  const std::vector<SearchTrial> trials = ExpandSearchTrials(spec.value());
  // C(4, 3) + C(4, 4) = 5 combinations, 2 trials, 3 strategies.
  ASSERT_EQ(trials.size(), 5u * 2u * 3u);
  std::set<std::string> keys;
  for (const SearchTrial& t : trials) keys.insert(t.key);
  EXPECT_EQ(keys.size(), trials.size());
  // Per strategy: the combinations of three first, in order, then all four.
  EXPECT_EQ(trials[0].products, (std::vector<std::string>{"tea", "cereal", "pasta"}));
  EXPECT_EQ(trials[2].products, (std::vector<std::string>{"tea", "cereal", "household"}));
  EXPECT_EQ(trials[8].products, (std::vector<std::string>{"tea", "cereal", "pasta", "household"}));
  // The second trial of each combination has people, 1, 2, 3, 1, 2 of them.
  std::vector<int> people;
  for (std::size_t i = 0; i < 10; ++i) people.push_back(trials[i].people);
  EXPECT_EQ(people, (std::vector<int>{0, 1, 0, 2, 0, 3, 0, 1, 0, 2}));
  // Every strategy meets the same worlds.
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(trials[i].seed, trials[i + 10].seed);
    EXPECT_EQ(trials[i].people, trials[i + 20].people);
    EXPECT_EQ(trials[i + 10].strategy, "nearest-aisle");
  }
}

TEST(SearchTable, TableTwoHasTenTrialsOfAllFourProducts) {
  auto spec = LoadSearchTable(kTables + "table2.yaml");
  ASSERT_TRUE(spec.ok()) << spec.error().ToString();
  const std::vector<SearchTrial> trials = ExpandSearchTrials(spec.value());
  ASSERT_EQ(trials.size(), 10u * 3u);
  int with_people = 0;
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(trials[i].products.size(), 4u);
    with_people += trials[i].people > 0;
    EXPECT_EQ(trials[i].people > 0, i >= 5) << i;
  }
  EXPECT_EQ(with_people, 5);
}

TEST(SearchTable, BadFilesNameTheFileLineAndReason) {
  testing::TempDir dir;
  const std::string base = "world: w.yaml\ncatalog: c.yaml\nproducts: [a, b]\n";
  struct Case {
    std::string text;
    std::string reason;
  };
  for (const Case& c : std::vector<Case>{
           {base + "strategies: [context, cleverest]\n", "unknown strategy 'cleverest'"},
           {base + "combinations: [3]\n", "combinations[0] must be a whole number from 1 to the number of products"},
           {base + "trials: 0\n", "trials"},
           {base + "people_trials: some\n", "people_trials must be none, half or all"},
           {base + "colour: blue\n", "colour"},
           {"world: w.yaml\ncatalog: c.yaml\nproducts: []\n", "products names no product"},
           {"world: [\n", "not valid YAML"},
       }) {
    const auto spec = LoadSearchTable(dir.Write("t.yaml", c.text));
    ASSERT_FALSE(spec.ok()) << c.text;
    EXPECT_THAT(spec.error().ToString(), HasSubstr("t.yaml")) << c.text;
    EXPECT_THAT(spec.error().ToString(), HasSubstr(c.reason)) << c.text;
  }
}

TEST(SearchTable, MarkdownShowsAttemptsPerProductAndTheirMeans) {
  testing::TempDir dir;
  const std::string table = dir.Write("t.yaml",
                                      "world: w.yaml\ncatalog: c.yaml\nproducts: [tea, pasta]\ntrials: 2\n"
                                      "people: 1\npeople_trials: half\n");
  auto spec = LoadSearchTable(table);
  ASSERT_TRUE(spec.ok()) << spec.error().ToString();
  const std::vector<SearchTrial> trials = ExpandSearchTrials(spec.value());
  ASSERT_EQ(trials.size(), 2u);
  std::filesystem::create_directories(dir.path() / "out/trials" / trials[0].key);
  dir.Write("out/trials/" + trials[0].key + "/search.json",
            R"({"time_s": 100.0, "aisle_searches": 3, "collisions": 0, "products": [
                 {"name": "tea", "found": true, "attempts": 1},
                 {"name": "pasta", "found": true, "attempts": 2}]})");
  auto md = SearchTableMarkdown(spec.value(), dir.File("out"));
  ASSERT_TRUE(md.ok()) << md.error().ToString();
  EXPECT_THAT(md.value(), HasSubstr("| 1.1 | 0 | 1 | 2 | 100.0 |"));
  EXPECT_THAT(md.value(), HasSubstr("| 1.2 | 1 | (not run) |"));
  // Attempts 1 and 2: mean 1.5, sample standard deviation 0.71; 100 s for two products.
  EXPECT_THAT(md.value(), HasSubstr("searches per product found 1.50 ± 0.71 without people"));
  EXPECT_THAT(md.value(), HasSubstr("time per product (s) 50.0 ± 0.0 without people"));
  EXPECT_THAT(md.value(), HasSubstr("Found 2 of 2 products"));
  EXPECT_THAT(md.value(), HasSubstr("1 trials not run"));
}

}  // namespace
}  // namespace contextslam::eval
