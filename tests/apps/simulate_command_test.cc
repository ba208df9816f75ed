// End-to-end: `contextslam simulate` refuses settings it cannot honour.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using testing::RunContextslam;
using testing::RunResult;

const std::string kWorld = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/circles.yaml";

// A seed of -1 would run as 2^64 - 1, which `map`'s 32-bit seed cannot repeat; a duration of
// NaN passes a "positive" check and never ends the run.
TEST(SimulateCommandTest, RejectsSeedsAndDurationsItCannotHonour) {
  testing::TempDir dir;
  const std::string log = dir.File("run.clf");
  const RunResult negative = RunContextslam("simulate " + kWorld + " -o " + log + " --seed -1 --duration 1");
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_THAT(negative.output, HasSubstr("--seed"));
  const RunResult huge = RunContextslam("simulate " + kWorld + " -o " + log + " --seed 4294967296 --duration 1");
  EXPECT_NE(huge.exit_code, 0);
  for (const std::string duration : {"nan", "inf", "1e300"}) {
    const RunResult run = RunContextslam("simulate " + kWorld + " -o " + log + " --duration " + duration);
    EXPECT_NE(run.exit_code, 0) << duration;
    EXPECT_THAT(run.output, HasSubstr("--duration")) << duration;
  }
  EXPECT_FALSE(std::filesystem::exists(log));
  const RunResult fine = RunContextslam("simulate " + kWorld + " -o " + log + " --seed 4294967295 --duration 1");
  EXPECT_EQ(fine.exit_code, 0) << fine.output;
}

}  // namespace
}  // namespace contextslam::apps
