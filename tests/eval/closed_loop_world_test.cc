#include "eval/closed_loop_world.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "eval/robot_contact.h"
#include "eval/world_loader.h"
#include "frontend/carmen_log_writer.h"
#include "frontend/sensor_frames.h"
#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 20 x 20 m of free floor inside a 0.2 m border wall; the robot starts at (2, 10) facing +x. No
// people, landmarks or products unless a test adds them.
World OpenWorld() {
  World world;
  world.name = "open";
  WallBitmap& walls = world.walls;
  walls.width = 400;
  walls.height = 400;
  walls.resolution_m = 0.05;
  walls.occupied.assign(walls.width * walls.height, 0);
  for (int iy = 0; iy < walls.height; ++iy) {
    for (int ix = 0; ix < walls.width; ++ix) {
      const bool border = ix < 4 || iy < 4 || ix >= walls.width - 4 || iy >= walls.height - 4;
      walls.occupied[iy * walls.width + ix] = border ? 1 : 0;
    }
  }
  world.robot.start = {2.0, 10.0, 0.0};
  world.robot.radius_m = 0.25;
  world.robot.speed_mps = 0.4;
  return world;
}

World LoadTinyWorld(const std::string& test) {
  const auto dir = testing::MakeTempDir(test);
  testing::WriteTinyPgm(dir);
  std::ofstream(dir / "world.yaml") << testing::TinyWorldYaml();
  auto world = LoadWorld((dir / "world.yaml").string());
  EXPECT_TRUE(world.ok()) << world.error().ToString();
  return world.value();
}

// Drives a fixed sequence of turns and straights, collecting every frame.
std::vector<frontend::SensorFrame> DriveScript(ClosedLoopWorld& sim) {
  std::vector<frontend::SensorFrame> frames;
  const double commands[][3] = {{0.4, 0.0, 2.0}, {0.2, 0.8, 1.5}, {0.0, -1.0, 0.75}, {0.4, 0.1, 3.0}, {0.3, 0.0, 0.33}};
  for (const auto& c : commands) {
    for (auto& frame : sim.Step(c[0], c[1], c[2]).frames) frames.push_back(std::move(frame));
  }
  return frames;
}

TEST(ClosedLoopWorldTest, DrivingStraightMovesAtTheCommandAndScansAtTheLidarRate) {
  const World world = OpenWorld();
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  std::vector<frontend::SensorFrame> frames;
  for (int i = 0; i < 50; ++i) {
    const StepSensors sensors = sim.Step(0.4, 0.0, 0.1);
    EXPECT_FALSE(sensors.collided);
    for (const auto& frame : sensors.frames) frames.push_back(frame);
  }
  EXPECT_NEAR(sim.time_s(), 5.0, 1e-9);
  EXPECT_NEAR(sim.true_pose().x_m, 4.0, 1e-6);
  EXPECT_NEAR(sim.true_pose().y_m, 10.0, 1e-9);
  EXPECT_NEAR(sim.distance_m(), 2.0, 1e-6);
  EXPECT_EQ(sim.collisions(), 0);
  // A scan at 0, 0.1, ..., 5.0 s: the one at time 0 comes with the first step.
  ASSERT_EQ(frames.size(), 51u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_NEAR(frames[i].timestamp_s, 0.1 * static_cast<double>(i), 1e-9);
    EXPECT_EQ(frames[i].scan.size(), static_cast<std::size_t>(world.sensors.lidar.beams));
  }
  // Odometry drifts from the truth only by its noise.
  const frontend::Pose2 odom = frames.back().odometry.pose;
  EXPECT_NEAR(odom.x_m, 4.0, 0.1);
  EXPECT_NEAR(odom.y_m, 10.0, 0.1);
  EXPECT_NEAR(odom.theta_rad, 0.0, 0.1);
  EXPECT_NEAR(frames.back().odometry.tv_mps, 0.4, 1e-12);
}

TEST(ClosedLoopWorldTest, CommandsAreLimitedToTheRobotsSpeedAndTurnRate) {
  ClosedLoopWorld sim(OpenWorld(), ClosedLoopOptions());
  sim.Step(1.0, 0.0, 2.0);
  EXPECT_NEAR(sim.distance_m(), 0.8, 1e-6);  // 0.4 m/s
  sim.Step(-3.0, 0.0, 1.0);
  EXPECT_NEAR(sim.true_pose().x_m, 2.4, 1e-6);
  sim.Step(0.0, 10.0, 1.0);
  EXPECT_NEAR(sim.true_pose().theta_rad, kMaxTurnRateRadps, 1e-6);
  EXPECT_NEAR(sim.true_pose().x_m, 2.4, 1e-6);  // a turn on the spot
}

TEST(ClosedLoopWorldTest, DrivingIntoAWallStopsTheRobotAndCountsOneCollision) {
  const World world = OpenWorld();
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  // 30 s at 0.4 m/s would go 12 m; the right wall begins at x = 19.8, 17.8 m ahead.
  int steps_with_contact = 0;
  for (int i = 0; i < 60; ++i) {
    if (sim.Step(0.4, 0.0, 1.0).collided) ++steps_with_contact;
  }
  EXPECT_EQ(sim.collisions(), 1);
  EXPECT_GT(steps_with_contact, 10);
  EXPECT_NEAR(sim.true_pose().x_m, 19.8 - world.robot.radius_m, 0.005);
  for (const auto& truth : frontend::TruePoses(sim.log())) {
    EXPECT_FALSE(DiscTouchesWalls(world.walls, truth.true_pose.Translation(), world.robot.radius_m));
    EXPECT_LT(truth.true_pose.x_m + world.robot.radius_m, 19.8);
  }
  // The blocked robot's odometry stands still too.
  const auto frames = frontend::BuildSensorFrames(sim.log());
  const frontend::Pose2 a = frames[frames.size() - 20].odometry.pose, b = frames.back().odometry.pose;
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
  // Backing off and driving in again is a second contact.
  sim.Step(-0.4, 0.0, 1.0);
  EXPECT_FALSE(sim.Step(0.0, 1.0, 1.0).collided);  // turning on the spot touches nothing
  sim.Step(0.0, -1.0, 1.0);
  sim.Step(0.4, 0.0, 3.0);
  EXPECT_EQ(sim.collisions(), 2);
}

TEST(ClosedLoopWorldTest, APersonWaitsForAStandingRobotOnItsPath) {
  World world = OpenWorld();
  world.robot.start = {10.0, 10.0, kPi / 2.0};  // facing the person
  PersonPath person;
  person.type = PersonPath::Type::kCircle;
  person.center_m = {10.0, 11.0};
  person.radius_m = 1.0;
  person.phase_rad = kPi;  // starts at (9, 11), reaches the robot at (10, 10) after about 3 s
  person.speed_mps = 0.5;
  world.people.push_back(person);
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  double nearest_m = 1e9;
  for (int i = 0; i < 20; ++i) {
    const StepSensors sensors = sim.Step(0.0, 0.0, 1.0);
    EXPECT_FALSE(sensors.collided);
    for (const auto& frame : sensors.frames) {
      for (float r : frame.scan.ranges_m) nearest_m = std::min<double>(nearest_m, r);
    }
  }
  EXPECT_EQ(sim.collisions(), 0);
  // The person came up to the robot (a leg within a few centimetres of its disc) and stopped
  // there instead of walking through it.
  EXPECT_GT(nearest_m, world.robot.radius_m);
  EXPECT_LT(nearest_m, world.robot.radius_m + kPersonKeepClearM + 0.05);
}

// A walker whose path runs through a robot that stands still waits a few seconds, then turns
// back, as a person in a narrow aisle would, instead of waiting for ever.
TEST(ClosedLoopWorldTest, AWalkerKeptWaitingTurnsBack) {
  World world = OpenWorld();
  world.robot.start = {10.0, 10.0, kPi / 2.0};  // facing the walker
  PersonPath walker;
  walker.type = PersonPath::Type::kWalker;
  walker.waypoints_m = {{10.0, 13.0}, {10.0, 6.0}};
  walker.speed_mps = 0.5;
  world.people.push_back(walker);
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  std::vector<double> nearest;  // per second, the nearest return ahead
  for (int i = 0; i < 20; ++i) {
    const StepSensors sensors = sim.Step(0.0, 0.0, 1.0);
    EXPECT_FALSE(sensors.collided);
    double n = 1e9;
    for (const auto& frame : sensors.frames) {
      for (float r : frame.scan.ranges_m) n = std::min<double>(n, r);
    }
    nearest.push_back(n);
  }
  EXPECT_EQ(sim.collisions(), 0);
  const auto closest = std::min_element(nearest.begin(), nearest.end());
  EXPECT_LT(*closest, world.robot.radius_m + kPersonKeepClearM + 0.05);  // it came up to the robot
  // It started 3 m off, so it reached the robot after about 5 s; 3 s later it walks away, back
  // to its path's start 3 m off (and then comes again, its path being out and back).
  EXPECT_GT(*std::max_element(closest, nearest.end()), *closest + 2.0);
}

// A walker whose path runs through a standing robot steps aside and walks past it: seen first on
// the robot's right, then on its left, never touching it.
TEST(ClosedLoopWorldTest, AWalkerStepsAsideToPassTheRobot) {
  World world = OpenWorld();
  world.robot.start = {10.0, 10.0, 0.0};  // facing +x; the walker comes up from -y
  PersonPath walker;
  walker.type = PersonPath::Type::kWalker;
  walker.waypoints_m = {{10.1, 6.0}, {10.1, 16.0}};
  walker.speed_mps = 0.5;
  world.people.push_back(walker);
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  bool seen_right = false, seen_left_after = false;
  for (int i = 0; i < 16; ++i) {
    const StepSensors sensors = sim.Step(0.0, 0.0, 1.0);
    EXPECT_FALSE(sensors.collided);
    for (const auto& frame : sensors.frames) {
      for (std::size_t b = 0; b < frame.scan.size(); ++b) {
        if (frame.scan.ranges_m[b] > 1.5) continue;
        const double bearing = frame.scan.BeamAngle(b);
        if (bearing < -0.5) seen_right = true;
        if (bearing > 0.5 && seen_right) seen_left_after = true;
      }
    }
  }
  EXPECT_EQ(sim.collisions(), 0);
  EXPECT_TRUE(seen_right);
  EXPECT_TRUE(seen_left_after);
}

TEST(ClosedLoopWorldTest, DrivingIntoAPersonCountsACollision) {
  World world = OpenWorld();
  PersonPath person;  // standing still 2 m ahead of the robot
  person.type = PersonPath::Type::kCircle;
  person.center_m = {4.0, 10.0};
  person.radius_m = 0.1;
  person.speed_mps = 0.0;
  world.people.push_back(person);
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  EXPECT_FALSE(sim.Step(0.4, 0.0, 3.0).collided);
  EXPECT_TRUE(sim.Step(0.4, 0.0, 3.0).collided);
  EXPECT_EQ(sim.collisions(), 1);
  // The body stands at (4.1, 10) facing +y, its legs 0.15 m to either side: the robot stops
  // touching the nearer leg (centre x = 3.95, radius 0.06).
  EXPECT_NEAR(sim.true_pose().x_m, 3.95 - 0.06 - world.robot.radius_m, 0.005);
}

TEST(ClosedLoopWorldTest, TheLogReplaysIntoTheSameFrames) {
  const World world = LoadTinyWorld("closed_loop_replay");
  ClosedLoopOptions options;
  options.seed = 3;
  ClosedLoopWorld sim(world, options);
  const std::vector<frontend::SensorFrame> stepped = DriveScript(sim);
  const std::vector<frontend::SensorFrame> replayed = frontend::BuildSensorFrames(sim.log());
  ASSERT_EQ(stepped.size(), replayed.size());
  std::size_t context = 0;
  for (std::size_t i = 0; i < stepped.size(); ++i) {
    const auto& a = stepped[i];
    const auto& b = replayed[i];
    EXPECT_EQ(a.timestamp_s, b.timestamp_s);
    EXPECT_EQ(a.scan.ranges_m, b.scan.ranges_m);
    EXPECT_EQ(a.scan.angle_min_rad, b.scan.angle_min_rad);
    EXPECT_EQ(a.scan.range_max_m, b.scan.range_max_m);
    EXPECT_EQ(a.odometry.pose.x_m, b.odometry.pose.x_m);
    EXPECT_EQ(a.odometry.pose.y_m, b.odometry.pose.y_m);
    EXPECT_EQ(a.odometry.pose.theta_rad, b.odometry.pose.theta_rad);
    EXPECT_EQ(a.odometry.tv_mps, b.odometry.tv_mps);
    EXPECT_EQ(a.odometry.rv_radps, b.odometry.rv_radps);
    ASSERT_EQ(a.context.size(), b.context.size());
    for (std::size_t j = 0; j < a.context.size(); ++j) {
      EXPECT_EQ(a.context[j].text, b.context[j].text);
      EXPECT_EQ(a.context[j].position_m, b.context[j].position_m);
      EXPECT_EQ(a.context[j].timestamp_s, b.context[j].timestamp_s);
    }
    context += a.context.size();
  }
  EXPECT_GT(context, 0u);  // the script passes the EXIT sign and the aisle sign
}

// A run of hours records no log, and its frames are those of a recorded run.
TEST(ClosedLoopWorldTest, WithoutRecordingTheLogStaysEmptyAndTheFramesAreTheSame) {
  const World world = LoadTinyWorld("closed_loop_unrecorded");
  ClosedLoopOptions options;
  options.seed = 3;
  ClosedLoopWorld recorded(world, options);
  options.record_log = false;
  ClosedLoopWorld unrecorded(world, options);
  const std::vector<frontend::SensorFrame> a = DriveScript(recorded);
  const std::vector<frontend::SensorFrame> b = DriveScript(unrecorded);
  EXPECT_FALSE(recorded.log().messages.empty());
  EXPECT_TRUE(unrecorded.log().messages.empty());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].scan.ranges_m, b[i].scan.ranges_m);
    EXPECT_EQ(a[i].odometry.pose.x_m, b[i].odometry.pose.x_m);
    EXPECT_EQ(a[i].context.size(), b[i].context.size());
  }
}

// Backing up keeps the odometry's heading (its noise model reads it as a negative translation).
TEST(ClosedLoopWorldTest, BackingUpKeepsTheOdometrysHeading) {
  ClosedLoopWorld sim(OpenWorld(), ClosedLoopOptions());
  sim.Step(0.4, 0.0, 2.0);
  const StepSensors back = sim.Step(-0.3, 0.0, 3.0);
  ASSERT_FALSE(back.frames.empty());
  EXPECT_NEAR(sim.true_pose().x_m, 2.0 + 0.8 - 0.9, 1e-6);
  const frontend::Pose2 odom = back.frames.back().odometry.pose;
  EXPECT_NEAR(odom.theta_rad, 0.0, 0.05);
  EXPECT_NEAR(odom.x_m, sim.true_pose().x_m, 0.1);
}

TEST(ClosedLoopWorldTest, TheSameCommandsGiveTheSameLog) {
  const World world = LoadTinyWorld("closed_loop_same");
  ClosedLoopOptions options;
  options.seed = 9;
  ClosedLoopWorld a(world, options), b(world, options);
  DriveScript(a);
  DriveScript(b);
  const std::string text = frontend::FormatCarmenLog(a.log());
  EXPECT_EQ(text, frontend::FormatCarmenLog(b.log()));
  EXPECT_NE(text.find("simulator_mode closed-loop"), std::string::npos);
  EXPECT_NE(text.find("TRUEPOS"), std::string::npos);
  options.seed = 10;
  ClosedLoopWorld c(world, options);
  DriveScript(c);
  EXPECT_NE(frontend::FormatCarmenLog(c.log()), text);
}

TEST(ClosedLoopWorldTest, PeopleOptionKeepsTheFirstPeople) {
  const World world = LoadTinyWorld("closed_loop_people");
  ClosedLoopOptions options;
  const std::size_t all = ClosedLoopWorld(world, options).people();
  EXPECT_EQ(all, 4u);  // two listed, two random
  options.people = 1;
  EXPECT_EQ(ClosedLoopWorld(world, options).people(), 1u);
  options.people = 0;
  EXPECT_EQ(ClosedLoopWorld(world, options).people(), 0u);
  options.people = 100;
  EXPECT_EQ(ClosedLoopWorld(world, options).people(), all);
}

TEST(ClosedLoopWorldTest, FacingAShelfInTheStoreSeesItsProduct) {
  auto loaded = LoadWorld(std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  const World& world = loaded.value();
  ASSERT_EQ(world.products[0].name, "tea");  // on the lower shelf of the first aisle, at (2.8, 0.42)
  ClosedLoopWorld sim(world, ClosedLoopOptions());
  // From the start (1, 2) facing +x: down to the first aisle's centre line, along it to x = 2.8,
  // then face the shelf.
  EXPECT_TRUE(sim.Step(0.0, -1.0, kPi / 2.0).products.empty());
  sim.Step(0.4, 0.0, 0.7 / 0.4);
  sim.Step(0.0, 1.0, kPi / 2.0);
  sim.Step(0.4, 0.0, 1.8 / 0.4);
  const StepSensors sensors = sim.Step(0.0, -1.0, kPi / 2.0);
  EXPECT_EQ(sim.collisions(), 0);
  EXPECT_NEAR(sim.true_pose().x_m, 2.8, 0.02);
  EXPECT_NEAR(sim.true_pose().y_m, 1.3, 0.02);
  ASSERT_FALSE(sensors.products.empty());
  const ProductSighting& tea = sensors.products.front();
  EXPECT_EQ(tea.product_index, 0u);
  EXPECT_EQ(tea.tag, 0);
  EXPECT_NEAR(tea.position_m.x(), 0.88, 0.03);  // straight ahead
  EXPECT_NEAR(tea.position_m.y(), 0.0, 0.03);
}

}  // namespace
}  // namespace contextslam::eval
