#include "eval/simulator.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "eval/world_loader.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/carmen_log_writer.h"
#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

World LoadTinyWorld(const std::string& test) {
  const auto dir = testing::MakeTempDir(test);
  testing::WriteTinyPgm(dir);
  std::ofstream(dir / "world.yaml") << testing::TinyWorldYaml();
  auto world = LoadWorld((dir / "world.yaml").string());
  EXPECT_TRUE(world.ok()) << world.error().ToString();
  return world.value();
}

std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SimulatorTest, SameSeedGivesTheSameLogByteForByte) {
  const World world = LoadTinyWorld("same_seed");
  SimulatorOptions options;
  options.seed = 5;
  options.duration_s = 30.0;
  auto a = Simulate(world, options);
  auto b = Simulate(world, options);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto dir = testing::MakeTempDir("same_seed_logs");
  ASSERT_TRUE(frontend::WriteCarmenLog((dir / "a.clf").string(), a.value().log).ok());
  ASSERT_TRUE(frontend::WriteCarmenLog((dir / "b.clf").string(), b.value().log).ok());
  const std::string bytes_a = FileBytes(dir / "a.clf");
  EXPECT_GT(bytes_a.size(), 100000u);
  EXPECT_EQ(bytes_a, FileBytes(dir / "b.clf"));
  // Another seed changes the noise (and so the bytes).
  options.seed = 6;
  auto c = Simulate(world, options);
  ASSERT_TRUE(c.ok());
  EXPECT_NE(frontend::FormatCarmenLog(c.value().log), frontend::FormatCarmenLog(a.value().log));
}

TEST(SimulatorTest, LegLabelsLeaveTheLogUnchangedAndMarkBeamsOnLegs) {
  const World world = LoadTinyWorld("leg_labels");
  SimulatorOptions options;
  options.seed = 5;
  options.duration_s = 20.0;
  auto plain = Simulate(world, options);
  options.leg_labels = true;
  auto labelled = Simulate(world, options);
  ASSERT_TRUE(plain.ok() && labelled.ok());
  EXPECT_EQ(frontend::FormatCarmenLog(labelled.value().log), frontend::FormatCarmenLog(plain.value().log));
  EXPECT_TRUE(plain.value().leg_hits.empty());
  ASSERT_EQ(labelled.value().leg_hits.size(), labelled.value().summary.scans);
  // Beams on legs end at a leg of the labelled person: never farther than the walls allow and
  // of a person the world has; some scans see people.
  std::size_t on_legs = 0;
  for (const auto& scan : labelled.value().leg_hits) {
    ASSERT_EQ(scan.size(), static_cast<std::size_t>(world.sensors.lidar.beams));
    for (const LegHit& hit : scan) {
      if (hit.person < 0) {
        EXPECT_EQ(hit.leg, -1);
        continue;
      }
      ++on_legs;
      EXPECT_LT(hit.person, static_cast<int>(labelled.value().summary.people));
      EXPECT_TRUE(hit.leg == 0 || hit.leg == 1);
    }
  }
  EXPECT_GT(on_legs, 100u);
}

TEST(SimulatorTest, LogReadsBackThroughTheCarmenReader) {
  World world = LoadTinyWorld("read_back");
  world.sensors.lidar.max_range_m = 3.0;  // so that some beams have no return
  SimulatorOptions options;
  options.seed = 1;
  options.duration_s = 20.0;
  auto sim = Simulate(world, options);
  ASSERT_TRUE(sim.ok());
  const std::string text = frontend::FormatCarmenLog(sim.value().log);
  auto log = frontend::ParseCarmenLog(text, "sim.clf", frontend::CarmenReadOptions());
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  // 20 s at 10 Hz lidar, 20 Hz odometry and 2 Hz camera, counting both ends (t = 0 and 20 s).
  const auto& counts = log.value().report.message_counts;
  EXPECT_EQ(counts.at("ROBOTLASER1"), 201u);
  EXPECT_EQ(counts.at("TRUEPOS"), 201u);
  EXPECT_EQ(counts.at("ODOM"), 401u);
  EXPECT_EQ(counts.at("CONTEXT"), 41u);
  EXPECT_TRUE(log.value().report.bad_lines.empty());

  std::size_t no_returns = 0, scans = 0, detections = 0;
  bool first_truth = true;
  for (const auto& message : log.value().messages) {
    if (const auto* laser = std::get_if<frontend::CarmenLaser>(&message)) {
      ++scans;
      EXPECT_EQ(laser->scan.size(), 271u);
      EXPECT_DOUBLE_EQ(laser->scan.range_max_m, 3.0);
      EXPECT_NEAR(laser->scan.laser_offset.x_m, 0.0, 1e-12);
      for (std::size_t i = 0; i < laser->scan.size(); ++i) {
        if (laser->scan.ranges_m[i] > 3.5f) {
          EXPECT_TRUE(laser->scan.IsNoReturn(i));
          ++no_returns;
        }
      }
    } else if (const auto* truth = std::get_if<frontend::CarmenTruePose>(&message)) {
      if (first_truth) {
        // The odometry frame starts at the true start pose (1, 1, 0).
        EXPECT_DOUBLE_EQ(truth->true_pose.x_m, 1.0);
        EXPECT_DOUBLE_EQ(truth->odom_pose.x_m, 1.0);
        EXPECT_DOUBLE_EQ(truth->odom_pose.y_m, 1.0);
        first_truth = false;
      }
    } else if (const auto* context = std::get_if<frontend::CarmenContext>(&message)) {
      detections += context->observations.size();
    }
  }
  EXPECT_EQ(scans, 201u);
  EXPECT_GT(no_returns, 0u);
  EXPECT_EQ(detections, sim.value().summary.context_detections);
}

TEST(SimulatorTest, DrivesTheRouteOnceByDefault) {
  const World world = LoadTinyWorld("route_once");
  auto sim = Simulate(world, SimulatorOptions());
  ASSERT_TRUE(sim.ok());
  const SimulationSummary& s = sim.value().summary;
  EXPECT_TRUE(s.route_finished);
  // (1,1) -> (4,1) -> (4,5) -> (8,5) -> (8,1): 3 + 4 + 4 + 4 = 15 m, each waypoint reached within
  // the 0.05 m tolerance.
  EXPECT_NEAR(s.distance_m, 15.0, 0.2);
  // At 0.5 m/s plus three quarter turns in place at up to 1 rad/s: at least 30 s.
  EXPECT_GT(s.duration_s, 30.0);
  EXPECT_LT(s.duration_s, 40.0);
  const auto* last_truth = [&]() -> const frontend::CarmenTruePose* {
    const frontend::CarmenTruePose* last = nullptr;
    for (const auto& m : sim.value().log.messages) {
      if (const auto* t = std::get_if<frontend::CarmenTruePose>(&m)) last = t;
    }
    return last;
  }();
  ASSERT_NE(last_truth, nullptr);
  EXPECT_NEAR(last_truth->true_pose.x_m, 8.0, 0.1);
  EXPECT_NEAR(last_truth->true_pose.y_m, 1.0, 0.1);
}

TEST(SimulatorTest, RejectsARouteTheWorldDoesNotHave) {
  const World world = LoadTinyWorld("bad_route");
  SimulatorOptions options;
  options.route = 3;
  auto sim = Simulate(world, options);
  ASSERT_FALSE(sim.ok());
  EXPECT_NE(sim.error().reason.find("route 3 does not exist"), std::string::npos);
}

}  // namespace
}  // namespace contextslam::eval
