// End-to-end: `contextslam search` in the store-like world finds a product closed loop, and the
// run it records maps again.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using testing::RunContextslam;
using testing::RunResult;

const std::string kWorlds = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/";

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

TEST(SearchCommandTest, FindsOneProductInTheStoreAndItsRecordMapsAgain) {
  testing::TempDir dir;
  const std::string out = dir.File("tea");
  const RunResult run = RunContextslam("search " + kWorlds + "store-like.yaml --products tea --seed 0 -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("tea: found"));
  const nlohmann::json result = ReadJson(out + "/search.json");
  ASSERT_FALSE(result.is_discarded());
  ASSERT_EQ(result["products"].size(), 1u);
  EXPECT_TRUE(result["products"][0]["found"].get<bool>());
  EXPECT_GE(result["products"][0]["attempts"].get<int>(), 1);
  EXPECT_EQ(result["collisions"].get<int>(), 0);
  EXPECT_TRUE(result["finished"].get<bool>());
  EXPECT_TRUE(result["returned_home"].get<bool>());
  // The robot reports the tag where the world puts tea (2.8, 0.42): its map frame is the
  // world's (odometry starts at the true start) up to the map's error, a few centimetres here.
  const auto& position = result["products"][0]["position_m"];
  EXPECT_NEAR(position[0].get<double>(), 2.8, 0.3);
  EXPECT_NEAR(position[1].get<double>(), 0.42, 0.3);
  // The state machine went through exploring, an aisle search and the return home.
  std::vector<std::string> states;
  for (const auto& t : result["transitions"]) states.push_back(t["to"].get<std::string>());
  EXPECT_THAT(states, ::testing::Contains("search-aisle"));
  EXPECT_THAT(states, ::testing::Contains("finish-search"));
  EXPECT_TRUE(std::filesystem::exists(out + "/search.png"));

  const RunResult map = RunContextslam("map " + out + "/search.clf.gz -o " + dir.File("map") + " --method rbpf");
  ASSERT_EQ(map.exit_code, 0) << map.output;
  const RunResult eval =
      RunContextslam("eval " + dir.File("map") + "/trajectory.tum --truth " + out + "/search.clf.gz --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const nlohmann::json figures = nlohmann::json::parse(eval.output.substr(eval.output.find('{')), nullptr, false);
  ASSERT_FALSE(figures.is_discarded()) << eval.output;
  EXPECT_LT(figures["rmse_m"].get<double>(), 0.3) << eval.output;
}

// A table of one trial per strategy: every trial runs, and the table shows its attempts.
TEST(SearchCommandTest, SearchTableRunsEveryTrialAndPrintsTheTable) {
  testing::TempDir dir;
  const std::string table =
      dir.Write("table.yaml", "world: " + kWorlds + "store-like.yaml\ncatalog: " + std::string(CONTEXTSLAM_SOURCE_DIR) +
                                  "/eval/search/store-like-products.yaml\n"
                                  "products: [pasta]\nstrategies: [context, nearest-aisle]\n");
  const RunResult run = RunContextslam("search-table " + table + " -o " + dir.File("out") + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("### context"));
  EXPECT_THAT(run.output, HasSubstr("### nearest-aisle"));
  EXPECT_THAT(run.output, HasSubstr("| context | 1/1 |"));
  EXPECT_THAT(run.output, HasSubstr("| nearest-aisle | 1/1 |"));
  for (const std::string key : {"context-01-1", "nearest-aisle-01-1"}) {
    const nlohmann::json result = ReadJson(dir.File("out/trials/" + key + "/search.json"));
    ASSERT_FALSE(result.is_discarded()) << key;
    EXPECT_TRUE(result["products"][0]["found"].get<bool>()) << key;
  }
  std::ifstream written(dir.File("out/table.md"));
  const std::string text((std::istreambuf_iterator<char>(written)), std::istreambuf_iterator<char>());
  EXPECT_THAT(run.output, HasSubstr(text.substr(0, 200)));
  // A product the catalog does not have stops the table before any trial runs.
  const std::string bad =
      dir.Write("bad.yaml", "world: " + kWorlds + "store-like.yaml\ncatalog: " + std::string(CONTEXTSLAM_SOURCE_DIR) +
                                "/eval/search/store-like-products.yaml\nproducts: [unicorns]\n");
  const RunResult refused = RunContextslam("search-table " + bad + " -o " + dir.File("bad"));
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.output, HasSubstr("'unicorns'"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("bad/trials/context-01-1")));
}

// The grocery store, seed 1: all four products are in the middle aisle, whose sign hangs 4 m
// inside it, beyond the camera's range from the entrance; a HONEY poster hangs in the dairy
// aisle. The robot drives in to read the middle aisle's sign, and searches that aisle only.
// (Before, it searched the dairy aisle first, then the middle one twice: once under an id the
// map lost as it showed the aisle in two pieces, once along one lane only.)
TEST(SearchCommandTest, InTheGroceryStoreTheRobotReadsTheSignAndSearchesOneAisleForAll) {
  testing::TempDir dir;
  const std::string out = dir.File("grocery");
  const RunResult run = RunContextslam("search " + kWorlds +
                                       "grocery-store.yaml --products crackers,cereal,granola,honey --seed 1 "
                                       "--people 0 -o " +
                                       out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json result = ReadJson(out + "/search.json");
  ASSERT_FALSE(result.is_discarded());
  ASSERT_EQ(result["products"].size(), 4u);
  for (const auto& product : result["products"]) {
    EXPECT_TRUE(product["found"].get<bool>()) << product.dump();
    EXPECT_EQ(product["attempts"].get<int>(), 1) << product.dump();
  }
  EXPECT_EQ(result["aisle_searches"].get<int>(), 1);
  bool read_a_sign = false;
  for (const auto& event : result["events"]) {
    read_a_sign = read_a_sign || event["what"].get<std::string>().find("to read its signs") != std::string::npos;
  }
  EXPECT_TRUE(read_a_sign);
  EXPECT_EQ(result["collisions"].get<int>(), 0);
}

// Products read from pictures: the tags in view drawn on their shelves and found again by the
// AprilTag detector, which alone tells the robot which product it sees and where.
TEST(SearchCommandTest, WithTagsFromImagesTheDetectorFindsTheProduct) {
  testing::TempDir dir;
  const std::string out = dir.File("tea");
  const RunResult run =
      RunContextslam("search " + kWorlds + "store-like.yaml --products tea --tags-from-images -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("tea: found, 1 attempt"));
  const nlohmann::json result = ReadJson(out + "/search.json");
  ASSERT_FALSE(result.is_discarded());
  const auto& position = result["products"][0]["position_m"];
  EXPECT_NEAR(position[0].get<double>(), 2.8, 0.3);  // where the world puts tea's tag, up to the map's error
  EXPECT_NEAR(position[1].get<double>(), 0.42, 0.3);
  EXPECT_GT(result["tags_read_from_images"].get<int>(), 0);  // the detector's sightings, not the camera's
}

TEST(SearchCommandTest, RejectsAProductTheCatalogDoesNotHave) {
  testing::TempDir dir;
  const RunResult run =
      RunContextslam("search " + kWorlds + "store-like.yaml --products tea,unicorns -o " + dir.File("out"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("store-like-products.yaml"));
  EXPECT_THAT(run.output, HasSubstr("'unicorns'"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out/search.json")));
}

}  // namespace
}  // namespace contextslam::apps
