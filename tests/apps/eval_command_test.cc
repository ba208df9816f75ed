// End-to-end: `contextslam eval` as a user runs it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

const std::string kSample = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/intel-excerpt.clf.gz";

// Three poses 1 m apart along x; the middle one is 0.1 m off sideways and the last one's heading
// is 2° off (quaternion (0, 0, sin 1°, cos 1°)).
const char kTrajectory[] =
    "# timestamp x y z qx qy qz qw\n"
    "1.000000 0 0 0 0 0 0 1\n"
    "2.000000 1 0.1 0 0 0 0 1\n"
    "3.000000 2 0 0 0 0 0.0174524064 0.9998476952\n";
// The true relations 1→2, 2→3, 1→3, and one whose second stamp is not in the trajectory.
const char kRelations[] =
    "1.000000 2.000000 1 0 0 0 0 0\n"
    "2.000000 3.000000 1 0 0 0 0 0\n"
    "1.000000 3.000000 2 0 0 0 0 0\n"
    "3.000000 4.000000 1 0 0 0 0 0\n";
// By hand: translation errors 0.1, 0.1, 0 m → mean 1/15 = 0.0667, population std sqrt(2)/30 =
// 0.0471; rotation errors 0°, 2°, 2° → mean 4/3 = 1.333, std sqrt(8/9) = 0.943.

TEST(EvalCommandTest, RelationsGiveTheHandComputedRelativeError) {
  testing::TempDir dir;
  const std::string traj = dir.Write("t.tum", kTrajectory);
  const std::string rel = dir.Write("t.relations", kRelations);
  const RunResult run = RunContextslam("eval " + traj + " --relations " + rel);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("3 matched, 1 unmatched"));
  EXPECT_THAT(run.output, HasSubstr("translational error: 0.0667 ± 0.0471 m"));
  EXPECT_THAT(run.output, HasSubstr("rotational error: 1.333 ± 0.943 deg"));

  const RunResult json = RunContextslam("eval " + traj + " --relations " + rel + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto figures = nlohmann::json::parse(json.output);
  EXPECT_EQ(figures["matched"], 3);
  EXPECT_EQ(figures["unmatched"], 1);
  EXPECT_NEAR(figures["translation_error_m"]["mean"].get<double>(), 1.0 / 15.0, 1e-9);
  EXPECT_NEAR(figures["translation_error_m"]["std"].get<double>(), std::sqrt(2.0) / 30.0, 1e-9);
  EXPECT_NEAR(figures["rotation_error_deg"]["mean"].get<double>(), 4.0 / 3.0, 1e-6);
  EXPECT_NEAR(figures["rotation_error_deg"]["std"].get<double>(), std::sqrt(8.0 / 9.0), 1e-6);
}

TEST(EvalCommandTest, TruthGivesTheRmseOfEquation21) {
  // Truth at t = 0 s (0, 0, 0) and t = 2 s (2, 0, 0); the estimate at t = 1 s is 0.3 m off the
  // interpolated truth (1, 0), at t = 2 s it is exact: RMSE = sqrt(0.09 / 2) = 0.2121 m.
  testing::TempDir dir;
  const std::string log = dir.Write("truth.log",
                                    "ODOM 0 0 0 0 0 0 0 h 0\n"
                                    "TRUEPOS 0 0 0 0 0 0 0 h 0\n"
                                    "ODOM 2 0 0 0 0 0 2 h 2\n"
                                    "TRUEPOS 2 0 0 2 0 0 2 h 2\n");
  const std::string traj = dir.Write("t.tum", "1.0 1 0.3 0 0 0 0 1\n2.0 2 0 0 0 0 0 1\n");
  const RunResult run = RunContextslam("eval " + traj + " --truth " + log);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("2 compared"));
  EXPECT_THAT(run.output, HasSubstr("RMSE (Eq. 21): 0.2121 m"));
  EXPECT_THAT(run.output, HasSubstr("heading RMSE: 0.000 deg"));
  EXPECT_THAT(run.output, HasSubstr("max error: 0.3000 m"));
  const RunResult json = RunContextslam("eval " + traj + " --truth " + log + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto figures = nlohmann::json::parse(json.output);
  EXPECT_EQ(figures["count"], 2);
  EXPECT_NEAR(figures["rmse_m"].get<double>(), std::sqrt(0.045), 1e-9);
  EXPECT_NEAR(figures["max_error_m"].get<double>(), 0.3, 1e-9);
}

TEST(EvalCommandTest, BadInputExitsNonZeroWithFileLineReason) {
  testing::TempDir dir;
  const std::string traj = dir.Write("t.tum", kTrajectory);
  const std::string rel = dir.Write("t.relations", kRelations);

  const RunResult missing = RunContextslam("eval " + dir.File("none.tum") + " --relations " + rel);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_EQ(missing.output, "contextslam eval: " + dir.File("none.tum") + ": no such file\n");

  const std::string bad_tum = dir.Write("bad.tum", "1.0 0 0 0 0 0 0 1\n2.0 1 0 zero 0 0 0 1\n");
  const RunResult tum = RunContextslam("eval " + bad_tum + " --relations " + rel);
  EXPECT_NE(tum.exit_code, 0);
  EXPECT_THAT(tum.output, HasSubstr(bad_tum + ":2: TUM line needs 8 numbers"));

  const std::string bad_rel = dir.Write("bad.relations", "1 2 1 0 0 0 0 0\n\n1 3 2 0 0 0\n");
  const RunResult relations = RunContextslam("eval " + traj + " --relations " + bad_rel);
  EXPECT_NE(relations.exit_code, 0);
  EXPECT_EQ(relations.output, "contextslam eval: " + bad_rel +
                                  ":3: relation line has 6 of 8 columns: timestamp1 timestamp2 x y z roll pitch yaw\n");

  const std::string other = dir.Write("other.relations", "7 8 1 0 0 0 0 0\n");
  const RunResult unmatched = RunContextslam("eval " + traj + " --relations " + other);
  EXPECT_NE(unmatched.exit_code, 0);
  EXPECT_THAT(unmatched.output, HasSubstr(other + ": no relation matched"));
  EXPECT_EQ(std::count(unmatched.output.begin(), unmatched.output.end(), '\n'), 1);

  const RunResult no_truth = RunContextslam("eval " + traj + " --truth " + kSample);
  EXPECT_NE(no_truth.exit_code, 0);
  EXPECT_THAT(no_truth.output, HasSubstr("holds no TRUEPOS message"));

  EXPECT_NE(RunContextslam("eval " + traj).exit_code, 0);
  EXPECT_NE(RunContextslam("eval " + traj + " --relations " + rel + " --truth " + kSample).exit_code, 0);
}

}  // namespace
}  // namespace contextslam::apps
