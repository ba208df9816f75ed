// End-to-end: the contextslam program as a user runs it.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "frontend/file_io.h"
#include "frontend/trajectory_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;

using testing::RunContextslam;
using testing::RunResult;

const std::string kSample = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/intel-excerpt.clf.gz";

TEST(MapCommandTest, MapsTheSampleLogIntoEveryOutput) {
  testing::TempDir dir;
  const std::string out = dir.File("out");
  const RunResult run = RunContextslam("map " + kSample + " -o " + out + " --method odometry");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"map.pgm", "map.yaml", "trajectory.tum", "map.png", "report.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  // One pose per scan of the excerpt (1,000), in time order.
  auto trajectory = frontend::ParseTum(frontend::ReadWholeFile(out + "/trajectory.tum").value(), "t");
  ASSERT_TRUE(trajectory.ok());
  ASSERT_EQ(trajectory.value().size(), 1000u);
  for (std::size_t i = 1; i < trajectory.value().size(); ++i) {
    ASSERT_LE(trajectory.value()[i - 1].timestamp_s, trajectory.value()[i].timestamp_s);
  }
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(out + "/report.json").value());
  EXPECT_EQ(report["scans"], 1000);
  EXPECT_EQ(report["log"]["messages"]["FLASER"], 1000);
  EXPECT_EQ(report["method"], "odometry");
  EXPECT_DOUBLE_EQ(report["config"]["grid"]["resolution_m"].get<double>(), 0.05);
  EXPECT_GT(report["wall_time_s"]["total"].get<double>(), 0.0);
  // The PGM's size matches the YAML's and the report's.
  const std::string pgm = frontend::ReadWholeFile(out + "/map.pgm").value();
  const std::string header = "P5\n# contextslam occupancy map\n" + std::to_string(report["map"]["width"].get<int>()) +
                             " " + std::to_string(report["map"]["height"].get<int>()) + "\n255\n";
  EXPECT_EQ(pgm.rfind(header, 0), 0u);
  EXPECT_EQ(pgm.size(),
            header.size() + report["map"]["width"].get<std::size_t>() * report["map"]["height"].get<std::size_t>());
  // Same input, same output.
  const std::string again = dir.File("again");
  ASSERT_EQ(RunContextslam("map " + kSample + " -o " + again).exit_code, 0);
  EXPECT_EQ(frontend::ReadWholeFile(again + "/map.pgm").value(), pgm);
  EXPECT_EQ(frontend::ReadWholeFile(again + "/trajectory.tum").value(),
            frontend::ReadWholeFile(out + "/trajectory.tum").value());
}

TEST(MapCommandTest, FusedWritesTheGraphTheCrossCheckAndTheFilterResultBeside) {
  testing::TempDir dir;
  const std::string log = dir.File("store.clf");
  const std::string world = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml";
  ASSERT_EQ(RunContextslam("simulate " + world + " -o " + log + " --duration 60 --seed 1").exit_code, 0);
  const std::string out = dir.File("fused");
  const RunResult run = RunContextslam("map " + log + " -o " + out + " --method fused");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"map.pgm", "map.yaml", "trajectory.tum", "map.png", "context.json", "graph.g2o",
                           "cross_check.png", "filter/map.pgm", "filter/map.yaml", "filter/trajectory.tum",
                           "filter/map.png", "filter/context.json", "report.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(out + "/report.json").value());
  const auto& backend = report["backend"];
  EXPECT_GT(backend["keyframes"].get<int>(), 10);
  EXPECT_GT(backend["landmarks"].get<int>(), 0);
  EXPECT_TRUE(backend["cross_check"]["verdict"] == "agree" || backend["cross_check"]["verdict"] == "disagree");
  EXPECT_EQ(backend["closures"].size(),
            backend["scan_closures"].get<std::size_t>() + backend["context_loop_closures"].get<std::size_t>());
  // graph.g2o is the solved graph: it reads back with as many vertices as the report says, and
  // context.json holds its landmarks.
  const RunResult optimized = RunContextslam("optimize " + out + "/graph.g2o -o " + dir.File("again.g2o"));
  ASSERT_EQ(optimized.exit_code, 0) << optimized.output;
  const auto context = nlohmann::json::parse(frontend::ReadWholeFile(out + "/context.json").value());
  EXPECT_EQ(context["landmarks"].size(), backend["landmarks"].get<std::size_t>());
  // Both trajectories have a pose per scan and stay near the simulated truth.
  for (const std::string& trajectory : {out + "/trajectory.tum", out + "/filter/trajectory.tum"}) {
    const RunResult eval = RunContextslam("eval " + trajectory + " --truth " + log);
    ASSERT_EQ(eval.exit_code, 0) << eval.output;
    const auto at = eval.output.find("RMSE (Eq. 21): ");
    ASSERT_NE(at, std::string::npos) << eval.output;
    // A minute of the store run: the filter is within a decimetre or so (0.03-0.09 m seen over
    // seeds); a broken graph or a misplaced interpolation would be off by metres.
    EXPECT_LT(std::stod(eval.output.substr(at + 15)), 0.2) << trajectory;
  }
  // Same seed, same output, whatever the thread count: the filter, the submaps, the scan
  // matches and the alignment all run in parallel.
  const std::string two = dir.File("two-threads");
  ASSERT_EQ(RunContextslam("map " + log + " -o " + two + " --method fused --threads 2").exit_code, 0);
  for (const char* name : {"trajectory.tum", "graph.g2o", "context.json", "map.pgm"}) {
    EXPECT_EQ(frontend::ReadWholeFile(two + "/" + name).value(), frontend::ReadWholeFile(out + "/" + name).value())
        << name;
  }
  // The online graph is the robot's, off by default; with it the report says what it did, and
  // the map is the same (Finish() runs the offline backend either way).
  EXPECT_FALSE(report.contains("online"));
  const std::string online = dir.File("online");
  ASSERT_EQ(RunContextslam("map " + log + " -o " + online + " --method fused --online-graph").exit_code, 0);
  const auto online_report = nlohmann::json::parse(frontend::ReadWholeFile(online + "/report.json").value());
  ASSERT_TRUE(online_report.contains("online"));
  EXPECT_GT(online_report["online"]["keyframes"].get<int>(), 10);
  EXPECT_GT(online_report["online"]["solves"].get<int>(), 0);
  for (const char* name : {"trajectory.tum", "graph.g2o", "map.pgm"}) {
    EXPECT_EQ(frontend::ReadWholeFile(online + "/" + name).value(), frontend::ReadWholeFile(out + "/" + name).value())
        << name;
  }
}

// The RMSE (Eq. 21) that 'contextslam eval TRAJ --truth LOG' prints.
double RmseToTruth(const std::string& trajectory, const std::string& log) {
  const RunResult run = RunContextslam("eval " + trajectory + " --truth " + log);
  const std::string key = "RMSE (Eq. 21): ";
  const std::size_t at = run.output.find(key);
  if (run.exit_code != 0 || at == std::string::npos) return -1.0;
  return std::stod(run.output.substr(at + key.size()));
}

TEST(MapCommandTest, SmoothRefinementPlacesTheStoreScansCloserToTheTruth) {
  // The simulated store sample has the true poses. The hill climbing's score is piecewise
  // constant below a cell, the smooth alignment's field is not: measured 0.0401 m RMSE for the
  // smooth placement (the default) against 0.0431 m, a margin the sample's fixed seed keeps.
  const std::string store = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/store-like.clf.gz";
  testing::TempDir dir;
  const std::string hill_config = dir.Write("hill.yaml", "smooth_refinement: false\n");
  ASSERT_EQ(
      RunContextslam("map " + store + " -o " + dir.File("hill") + " --method rbpf --config " + hill_config).exit_code,
      0);
  const RunResult smooth = RunContextslam("map " + store + " -o " + dir.File("smooth") + " --method rbpf");
  ASSERT_EQ(smooth.exit_code, 0) << smooth.output;
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("smooth") + "/report.json").value());
  EXPECT_TRUE(report["config"]["smooth_refinement"].get<bool>());
  EXPECT_GT(report["filter"]["refined_scans"].get<int>(), 1000);  // of 1,674 scans
  const auto hill_report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("hill") + "/report.json").value());
  EXPECT_FALSE(hill_report["config"]["smooth_refinement"].get<bool>());
  const double hill_rmse = RmseToTruth(dir.File("hill") + "/trajectory.tum", store);
  const double smooth_rmse = RmseToTruth(dir.File("smooth") + "/trajectory.tum", store);
  ASSERT_GT(hill_rmse, 0.0);
  ASSERT_GT(smooth_rmse, 0.0);
  EXPECT_LT(smooth_rmse, hill_rmse);
}

TEST(MapCommandTest, TheFusedMapsSwitchLeavesTheFiltersPlacementOn) {
  // The smooth placement reads the fused map's alignment settings, but not its switch.
  const std::string store = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/store-like.clf.gz";
  testing::TempDir dir;
  const std::string config = dir.Write("c.yaml", "fused_map:\n  refinement:\n    enabled: false\n");
  const RunResult run = RunContextslam("map " + store + " -o " + dir.File("out") + " --method rbpf --config " + config);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("out") + "/report.json").value());
  EXPECT_GT(report["filter"]["refined_scans"].get<int>(), 1000);  // of 1,674 scans
}

TEST(MapCommandTest, TheFusedMapIsMovedSoThatItsFirstScanLiesWhereTheRobotStarted) {
  // The store sample's robot starts at its first odometry pose, (1, 2) facing along x, and the
  // simulator's ground truth starts there too.
  const std::string store = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/store-like.clf.gz";
  testing::TempDir dir;
  const std::string kept_config = dir.Write("kept.yaml", "fused_map:\n  anchor_to_start: false\n");
  ASSERT_EQ(
      RunContextslam("map " + store + " -o " + dir.File("kept") + " --method fused --config " + kept_config).exit_code,
      0);
  const RunResult run = RunContextslam("map " + store + " -o " + dir.File("anchored") + " --method fused");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("anchored") + "/report.json").value());
  ASSERT_TRUE(report["backend"]["anchored_to_start"].get<bool>());
  const auto kept_report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("kept") + "/report.json").value());
  EXPECT_FALSE(kept_report["backend"]["anchored_to_start"].get<bool>());
  const auto trajectory =
      frontend::ParseTum(frontend::ReadWholeFile(dir.File("anchored") + "/trajectory.tum").value(), "anchored");
  ASSERT_TRUE(trajectory.ok());
  EXPECT_NEAR(trajectory.value().front().pose.x_m, 1.0, 1e-6);
  EXPECT_NEAR(trajectory.value().front().pose.y_m, 2.0, 1e-6);
  EXPECT_NEAR(trajectory.value().front().pose.theta_rad, 0.0, 1e-6);
  // Left in the graph's frame, the map lies a few centimetres off the truth as a whole (seed 0:
  // 0.049 m RMSE); moved, half that (0.023 m).
  const double kept_rmse = RmseToTruth(dir.File("kept") + "/trajectory.tum", store);
  const double anchored_rmse = RmseToTruth(dir.File("anchored") + "/trajectory.tum", store);
  ASSERT_GT(kept_rmse, 0.0);
  ASSERT_GT(anchored_rmse, 0.0);
  EXPECT_LT(anchored_rmse, 0.75 * kept_rmse);
  // The landmarks moved with the map: each is the kept one moved by the reported motion.
  const auto& by = report["backend"]["moved_by"];
  const frontend::Pose2 moved_by(by["x_m"].get<double>(), by["y_m"].get<double>(), by["theta_rad"].get<double>());
  const auto kept = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("kept") + "/context.json").value());
  const auto moved = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("anchored") + "/context.json").value());
  ASSERT_EQ(kept["landmarks"].size(), moved["landmarks"].size());
  ASSERT_GT(kept["landmarks"].size(), 0u);
  for (std::size_t i = 0; i < kept["landmarks"].size(); ++i) {
    const auto& a = kept["landmarks"][i];
    const auto& b = moved["landmarks"][i];
    EXPECT_EQ(a["text"], b["text"]);
    const Eigen::Vector2d expected = moved_by.TransformPoint({a["mean"][0].get<double>(), a["mean"][1].get<double>()});
    EXPECT_NEAR(b["mean"][0].get<double>(), expected.x(), 1e-9) << a["text"];
    EXPECT_NEAR(b["mean"][1].get<double>(), expected.y(), 1e-9) << a["text"];
  }
}

TEST(MapCommandTest, BadLogStopsWithFileLineReasonAndWritesNothing) {
  testing::TempDir dir;
  const std::string log = dir.Write("bad.log",
                                    "ODOM 0 0 0 0 0 0 1 h 1\nFLASER 2 1 nan 0 0 0 0 0 0 2 h 2\n"
                                    "FLASER 2 1 1.5 0 0 0 0 0 0 3 h 3\n");
  const RunResult run = RunContextslam("map " + log + " -o " + dir.File("out"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr(log + ":2: FLASER reading 1 is 'nan'"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out")));

  // Leniently, the bad line is skipped and listed.
  const RunResult lenient = RunContextslam("map " + log + " -o " + dir.File("out") + " --skip-bad-lines");
  ASSERT_EQ(lenient.exit_code, 0) << lenient.output;
  const auto report = nlohmann::json::parse(frontend::ReadWholeFile(dir.File("out/report.json")).value());
  EXPECT_EQ(report["log"]["bad_line_count"], 1);
  EXPECT_EQ(report["log"]["bad_lines"][0]["line"], 2);
}

TEST(MapCommandTest, ReversingOdometryIntegratedFromTheUnsignedSpeedIsMirrored) {
  testing::TempDir dir;
  // The robot backs up at 0.5 m/s (negative ODOM velocity) but the scans' odometry poses move
  // forward along the heading, 0.1 m per scan: the true path is x = 0, -0.1, -0.2.
  const std::string log = dir.Write("reversing.log",
                                    "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                                    "FLASER 2 1 1 0 0 0 0 0 0 1.0 h 1.0\n"
                                    "ODOM 0.1 0 0 -0.5 0 0 1.2 h 1.2\n"
                                    "FLASER 2 1 1 0.1 0 0 0.1 0 0 1.2 h 1.2\n"
                                    "ODOM 0.2 0 0 -0.5 0 0 1.4 h 1.4\n"
                                    "FLASER 2 1 1 0.2 0 0 0.2 0 0 1.4 h 1.4\n");
  const std::string off = dir.Write("off.yaml", "mirror_unsigned_reversing: false\n");
  for (const bool mirror : {true, false}) {
    const std::string out = dir.File(mirror ? "mirrored" : "raw");
    const RunResult run = RunContextslam("map " + log + " -o " + out + " --method odometry" +
                                         (mirror ? std::string() : " --config " + off));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto report = nlohmann::json::parse(frontend::ReadWholeFile(out + "/report.json").value());
    EXPECT_EQ(report["odometry_steps_mirrored"], mirror ? 2 : 0);
    auto trajectory = frontend::ParseTum(frontend::ReadWholeFile(out + "/trajectory.tum").value(), "t");
    ASSERT_TRUE(trajectory.ok());
    ASSERT_EQ(trajectory.value().size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(trajectory.value()[i].pose.x_m, (mirror ? -0.1 : 0.1) * static_cast<double>(i), 1e-9) << i;
    }
  }
}

TEST(MapCommandTest, LogWithoutScansIsAnError) {
  testing::TempDir dir;
  const std::string log = dir.Write("odom.log", "ODOM 0 0 0 0 0 0 1 h 1\n");
  const RunResult run = RunContextslam("map " + log + " -o " + dir.File("out"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("no laser scan"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out")));
}

TEST(MapCommandTest, MissingAndEmptyFilesAreErrors) {
  testing::TempDir dir;
  EXPECT_NE(RunContextslam("map " + dir.File("absent.log") + " -o " + dir.File("out")).exit_code, 0);
  const RunResult empty = RunContextslam("map " + dir.Write("empty.log", "") + " -o " + dir.File("out"));
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_THAT(empty.output, HasSubstr("empty.log: file is empty"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out")));
}

TEST(MapCommandTest, HelpAndPrintConfig) {
  const RunResult help = RunContextslam("map --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.output, HasSubstr("--skip-bad-lines"));
  EXPECT_EQ(RunContextslam("--help").exit_code, 0);
  const RunResult config = RunContextslam("map --print-config --resolution 0.1");
  EXPECT_EQ(config.exit_code, 0);
  EXPECT_THAT(config.output, HasSubstr("resolution_m: 0.1"));
  EXPECT_THAT(config.output, HasSubstr("reorder_window_s: 2"));
  EXPECT_NE(RunContextslam("map " + kSample + " -o /tmp/x --method nonsense").exit_code, 0);
  EXPECT_NE(RunContextslam("frobnicate").exit_code, 0);
}

// The output folder is checked before the log is read: a run that could not write its results
// fails at once, with the system's reason.
TEST(MapCommandTest, AnUnwritableOutputFolderFailsBeforeTheRun) {
  testing::TempDir dir;
  const std::string file = dir.Write("taken", "a file");
  const RunResult run = RunContextslam("map " + dir.Write("garbage.log", "not a log\n") + " -o " + file + "/out");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr(file + "/out: " + file + " is not a folder"));
  EXPECT_THAT(run.output, ::testing::Not(HasSubstr("garbage.log")));
}

// A folder reused by a run of another method keeps nothing of the earlier run.
TEST(MapCommandTest, ARunIntoAReusedFolderLeavesNothingOfTheEarlierRun) {
  testing::TempDir dir;
  const std::string out = dir.File("out");
  std::filesystem::create_directories(out + "/filter");
  for (const std::string name : {"report.json", "graph.g2o", "cross_check.png", "context.json", "filter/map.pgm"}) {
    dir.Write("out/" + name, "from an earlier run");
  }
  dir.Write("out/notes.txt", "the user's own");
  const RunResult run = RunContextslam("map " + kSample + " -o " + out + " --method odometry");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const std::string name : {"graph.g2o", "cross_check.png", "context.json", "filter"}) {
    EXPECT_FALSE(std::filesystem::exists(out + "/" + name)) << name;
  }
  EXPECT_NE(frontend::ReadWholeFile(out + "/report.json").value(), "from an earlier run");
  EXPECT_TRUE(std::filesystem::exists(out + "/notes.txt"));
}

// A disk that fills while the results are written (a file-size limit stands in for it: past it
// a write fails with EFBIG as it would with ENOSPC) fails the run with the system's reason, and
// the reused folder is left with no report.json, of this run or the earlier one (so it does not
// pass for a complete run) and no temporary file.
TEST(MapCommandTest, ADiskThatFillsFailsTheRunAndLeavesNoReport) {
  if (testing::RunCommand("prlimit --version").exit_code != 0) GTEST_SKIP() << "prlimit (util-linux) is missing";
  testing::TempDir dir;
  const std::string out = dir.File("out");
  ASSERT_EQ(RunContextslam("map " + kSample + " -o " + out + " --method odometry").exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(out + "/report.json"));
  ASSERT_GT(std::filesystem::file_size(out + "/map.pgm"), 20000u);  // so the limit below cuts it
  const RunResult full = testing::RunCommand("prlimit --fsize=20000 " + std::string(CONTEXTSLAM_BINARY) + " map " +
                                             kSample + " -o " + out + " --method odometry");
  EXPECT_NE(full.exit_code, 0);
  EXPECT_THAT(full.output, HasSubstr("File too large"));
  EXPECT_FALSE(std::filesystem::exists(out + "/report.json"));
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

// One absurd number in a log or on the command line is a clear error, not a run that exhausts
// memory or writes a map nobody can open.
TEST(MapCommandTest, AbsurdNumbersAreErrorsBeforeTheRun) {
  testing::TempDir dir;
  const std::string out = dir.File("out");
  const RunResult threads = RunContextslam("map " + kSample + " -o " + out + " --threads 65537");
  EXPECT_NE(threads.exit_code, 0);
  EXPECT_THAT(threads.output, HasSubstr("--threads 65537 is beyond limits.max_threads"));
  const RunResult fine = RunContextslam("map " + kSample + " -o " + out + " --resolution 1e-9");
  EXPECT_NE(fine.exit_code, 0);
  EXPECT_THAT(fine.output, HasSubstr("beyond limits.max_map_cells"));
  const RunResult infinite = RunContextslam("map " + kSample + " -o " + out + " --resolution inf");
  EXPECT_NE(infinite.exit_code, 0);
  EXPECT_THAT(infinite.output, HasSubstr("grid.resolution_m must be a finite number"));
  const std::string spike = dir.Write("spike.log",
                                      "FLASER 2 1 1 0 0 0 0 0 0 1 h 1\n"
                                      "FLASER 2 1 1 0 0 0 1000000 0 0 2 h 2\n"
                                      "FLASER 2 1 1 0 0 0 0.1 0 0 3 h 3\n");
  const RunResult jump = RunContextslam("map " + spike + " -o " + out + " --method rbpf");
  EXPECT_NE(jump.exit_code, 0);
  EXPECT_THAT(jump.output, HasSubstr(spike + ":2: FLASER odometry pose jumps 1e+06 m"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace contextslam::apps
