// End-to-end: `contextslam legs`, `train-legs` and `map` with leg detection.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "frontend/file_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using testing::RunContextslam;
using testing::RunResult;

const std::string kWorld = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like-walkers.yaml";

TEST(LegsCommandTest, WritesOneDetectionLinePerScanAndAPicture) {
  testing::TempDir dir;
  const std::string log = dir.File("walkers.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 30 --seed 3").exit_code, 0);
  const std::string out = dir.File("legs");
  const RunResult run = RunContextslam("legs " + log + " -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream lines(out + "/detections.jsonl");
  std::string line;
  std::size_t count = 0, people = 0;
  double last = -1.0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_GT(j["timestamp"].get<double>(), last);
    last = j["timestamp"].get<double>();
    for (const auto& p : j["people"]) {
      ++people;
      EXPECT_GE(p["confidence"].get<double>(), 0.5);
      EXPECT_LE(p["confidence"].get<double>(), 1.0);
      EXPECT_LT(std::hypot(p["x"].get<double>(), p["y"].get<double>()), 30.0);
    }
    ++count;
  }
  EXPECT_EQ(count, 301u);  // 30 s at 10 Hz, from 0 s to 30 s
  EXPECT_GT(people, 10u);  // three walkers in a small store
  EXPECT_GT(std::filesystem::file_size(out + "/scans.png"), 1000u);
}

TEST(LegsCommandTest, AMissingOrCorruptModelIsAClearError) {
  testing::TempDir dir;
  const std::string log = dir.File("walkers.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 2 --seed 3").exit_code, 0);
  RunResult run = RunContextslam("legs " + log + " -o " + dir.File("o") + " --model /nonexistent/legs.yml");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("/nonexistent/legs.yml: leg model not found"));
  const std::string corrupt = dir.Write("corrupt.yml", "%YAML:1.0\n---\nopencv_ml_rtrees: {trees: [\n");
  const std::string config = dir.Write("c.yaml", "legs:\n  enabled: true\n  model: " + corrupt + "\n");
  run = RunContextslam("map " + log + " -o " + dir.File("m") + " --config " + config);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr(corrupt + ": "));
  EXPECT_THAT(run.output, HasSubstr("leg model"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("m") + "/map.pgm"));
}

TEST(TrainLegsCommandTest, TrainsAModelThatLoadsAndPrintsTheTable) {
  testing::TempDir dir;
  const std::string model = dir.File("legs.yml");
  const RunResult run =
      RunContextslam("train-legs " + kWorld + " -o " + model + " --seeds 5 --test-seeds 6 --scan-stride 20 --trees 10");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("precision"));
  EXPECT_THAT(run.output, HasSubstr("held-out seeds 6"));
  // The same data and seed give the same model, byte for byte.
  const std::string again = dir.File("again.yml");
  ASSERT_EQ(
      RunContextslam("train-legs " + kWorld + " -o " + again + " --seeds 5 --test-seeds 6 --scan-stride 20 --trees 10")
          .exit_code,
      0);
  EXPECT_EQ(frontend::ReadWholeFile(again).value(), frontend::ReadWholeFile(model).value());
  const std::string log = dir.File("walkers.clf");
  ASSERT_EQ(RunContextslam("simulate " + kWorld + " -o " + log + " --duration 5 --seed 3").exit_code, 0);
  const RunResult legs = RunContextslam("legs " + log + " -o " + dir.File("o") + " --model " + model);
  EXPECT_EQ(legs.exit_code, 0) << legs.output;
  // A seed both trained on and held out is refused.
  EXPECT_NE(RunContextslam("train-legs " + kWorld + " -o " + model + " --seeds 5 --test-seeds 5").exit_code, 0);
  // So is a world both trained on and held out.
  const RunResult same = RunContextslam("train-legs " + kWorld + " --test-world " + kWorld + " -o " + model);
  EXPECT_NE(same.exit_code, 0);
  EXPECT_THAT(same.output, HasSubstr("both a training and a test world"));
}

}  // namespace
}  // namespace contextslam::apps
