#include "eval/world_loader.h"

#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/eval/tiny_world.h"

namespace contextslam::eval {
namespace {

using ::testing::HasSubstr;

// Writes 'yaml' next to the tiny bitmap and loads it.
frontend::Result<World> LoadTiny(const std::string& test, const std::string& yaml, bool with_image = true) {
  const auto dir = testing::MakeTempDir(test);
  if (with_image) testing::WriteTinyPgm(dir);
  const auto path = dir / "world.yaml";
  std::ofstream(path) << yaml;
  return LoadWorld(path.string());
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(WorldLoaderTest, ReadsEveryFieldOfAValidWorld) {
  auto world = LoadTiny("valid", testing::TinyWorldYaml());
  ASSERT_TRUE(world.ok()) << world.error().ToString();
  const World& w = world.value();
  EXPECT_EQ(w.walls.width, 200);
  EXPECT_EQ(w.walls.height, 120);
  // Bitmap row 0 is the top: the inner wall stands at the bottom (y < 4) and not at the top.
  EXPECT_TRUE(w.walls.IsWall({5.1, 1.0}));
  EXPECT_FALSE(w.walls.IsWall({5.1, 5.0}));
  EXPECT_FALSE(w.walls.IsWall({1.0, 1.0}));
  EXPECT_DOUBLE_EQ(w.robot.start.x_m, 1.0);
  EXPECT_DOUBLE_EQ(w.robot.home_m.y(), 1.0);  // defaults to start
  EXPECT_DOUBLE_EQ(w.robot.speed_mps, 0.5);
  ASSERT_EQ(w.routes.size(), 1u);
  EXPECT_EQ(w.routes[0].size(), 4u);
  ASSERT_EQ(w.landmarks.size(), 1u);
  EXPECT_EQ(w.landmarks[0].text, "EXIT");
  EXPECT_EQ(w.random_landmarks.count, 3);
  ASSERT_EQ(w.signs.size(), 1u);
  EXPECT_EQ(w.signs[0].texts.size(), 2u);
  ASSERT_EQ(w.products.size(), 1u);
  EXPECT_EQ(w.products[0].tag, 3);
  ASSERT_EQ(w.people.size(), 2u);
  EXPECT_EQ(w.people[1].type, PersonPath::Type::kWalker);
  EXPECT_EQ(w.random_people.count, 2);
  EXPECT_EQ(w.sensors.lidar.beams, 271);
  EXPECT_DOUBLE_EQ(w.sensors.odometry.alpha[2], 0.05);
}

TEST(WorldLoaderTest, RejectsUnknownKeyByName) {
  auto world =
      LoadTiny("unknown_key", Replace(testing::TinyWorldYaml(), "  speed: 0.5\n", "  speed: 0.5\n  colour: red\n"));
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("unknown key 'colour'"));
  EXPECT_THAT(world.error().reason, HasSubstr("robot"));
  EXPECT_EQ(world.error().line, 9u);  // the line of 'colour:'
  EXPECT_THAT(world.error().file, HasSubstr("world.yaml"));
}

TEST(WorldLoaderTest, RejectsUnknownSensorKey) {
  auto world =
      LoadTiny("unknown_sensor_key", Replace(testing::TinyWorldYaml(), "sigma: 0.01,", "sigma: 0.01, noise: 2,"));
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("unknown key 'noise' in 'sensors.lidar'"));
}

TEST(WorldLoaderTest, RejectsMissingImage) {
  auto world = LoadTiny("missing_image", testing::TinyWorldYaml(), /*with_image=*/false);
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("tiny.pgm"));
  EXPECT_THAT(world.error().reason, HasSubstr("does not exist"));
  EXPECT_EQ(world.error().line, 2u);
}

TEST(WorldLoaderTest, RejectsNegativeResolution) {
  auto world =
      LoadTiny("negative_resolution", Replace(testing::TinyWorldYaml(), "resolution: 0.05", "resolution: -0.05"));
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("'resolution' must be positive"));
  EXPECT_EQ(world.error().line, 3u);
}

TEST(WorldLoaderTest, RejectsRoutePointInsideAWall) {
  // (5.1, 2.0) lies in the inner wall x in [5.0, 5.2], y < 4.
  auto world = LoadTiny("route_in_wall", Replace(testing::TinyWorldYaml(), "[8.0, 5.0], [8.0, 1.0]", "[5.1, 2.0]"));
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("routes[0][2]"));
  EXPECT_THAT(world.error().reason, HasSubstr("inside a wall"));
}

TEST(WorldLoaderTest, RejectsRouteSegmentThroughAWall) {
  // Both ends are free, but the straight line from (4, 1) to (8, 1) crosses the inner wall.
  auto world = LoadTiny("route_through_wall",
                        Replace(testing::TinyWorldYaml(), "[[4.0, 1.0], [4.0, 5.0], [8.0, 5.0], [8.0, 1.0]]",
                                "[[4.0, 1.0], [8.0, 1.0]]"));
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("passes through a wall"));
}

TEST(WorldLoaderTest, RejectsBadValuesWithTheirKey) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"version: 1", "version: 2"}, "'version' must be 1"},
      {{"beams: 271", "beams: 2.5"}, "'sensors.lidar.beams' must be an integer"},
      {{"false_rate: 0.0", "false_rate: 1.5"}, "'sensors.context.false_rate' is a probability"},
      {{"alpha: [0.05, 0.01, 0.05, 0.01]", "alpha: [0.05, 0.01]"},
       "'sensors.odometry.alpha' must be a list of 4 numbers"},
      {{"type: walker", "type: runner"}, "must be 'circle' or 'walker'"},
      {{"tag: 3", "tag: -1"}, "'products[0].tag' must be an integer"},
      {{"start: [1.0, 1.0, 0.0]", "start: [1.0, x, 0.0]"}, "'robot.start' must be a number"},
      {{"start: [1.0, 1.0, 0.0]", "start: [0.1, 0.1, 0.0]"}, "'robot.start' (0.1, 0.1) is inside a wall"},
      {{"radius: 0.6", "radius: 0.0"}, "'people[0].radius' must be positive"},
      {{"origin: [0.0, 0.0]\n", ""}, "missing key 'origin'"},
      // Plausibility limits: counts and noise a simulator would otherwise allocate or run for.
      {{"beams: 271", "beams: 100000000"}, "'sensors.lidar.beams' must be an integer in 1..100000"},
      {{"alpha: [0.05, 0.01, 0.05, 0.01]", "alpha: [1e9, 0.01, 0.05, 0.01]"},
       "'sensors.odometry.alpha' values must be in 0..10"},
      {{"random_landmarks: {count: 3,", "random_landmarks: {count: 1000000000,"}, "'random_landmarks.count' must be"},
      {{"length: 6}", "length: 100000}"}, "'random_landmarks.length' must be an integer in 1..64"},
      {{"random_people: {count: 2,", "random_people: {count: 100000,"}, "'random_people.count' must be"},
      {{"sigma: 0.01,", "sigma: 1e308,"}, "'sensors.lidar.sigma' must be at most"},
      {{"sigma_r: 0.015,", "sigma_r: 1e300,"}, "'sensors.context.sigma_r' must be at most"},
  };
  int i = 0;
  for (const auto& [edit, reason] : cases) {
    auto world =
        LoadTiny("bad_value_" + std::to_string(i++), Replace(testing::TinyWorldYaml(), edit.first, edit.second));
    ASSERT_FALSE(world.ok()) << edit.second;
    EXPECT_THAT(world.error().reason, HasSubstr(reason)) << edit.second;
  }
}

TEST(WorldLoaderTest, RejectsInvalidYaml) {
  auto world = ParseWorld("version: 1\nimage: [unclosed\n", "broken.yaml", ".");
  ASSERT_FALSE(world.ok());
  EXPECT_THAT(world.error().reason, HasSubstr("not valid YAML"));
  EXPECT_EQ(world.error().file, "broken.yaml");
}

// The shipped worlds load, and the study worlds have the paper's size and counts.
TEST(WorldLoaderTest, LoadsTheShippedWorlds) {
  const std::string dir = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/";
  for (const std::string name : {"mixed", "dead-ends", "loops", "circles"}) {
    auto world = LoadWorld(dir + name + ".yaml");
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    EXPECT_NEAR(world.value().walls.WidthM(), 19.6, 1e-9) << name;
    EXPECT_NEAR(world.value().walls.HeightM(), 29.5, 1e-9) << name;
    EXPECT_EQ(world.value().routes.size(), 4u) << name;
    EXPECT_EQ(world.value().random_landmarks.count, 30) << name;
    EXPECT_EQ(world.value().random_people.count, 45) << name;
  }
  for (const std::string name : {"store-like", "store-like-walkers", "grocery-store"}) {
    auto world = LoadWorld(dir + name + ".yaml");
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    EXPECT_GE(world.value().routes.size(), 2u) << name;
    EXPECT_FALSE(world.value().signs.empty()) << name;
    EXPECT_FALSE(world.value().products.empty()) << name;
  }
  // The building-scale floor: at least 100 x 50 m, a laser of at most 30 m, and routes that
  // close a loop of at least 300 m.
  auto floor = LoadWorld(dir + "hospital-floor.yaml");
  ASSERT_TRUE(floor.ok()) << floor.error().ToString();
  EXPECT_GE(floor.value().walls.WidthM(), 100.0);
  EXPECT_GE(floor.value().walls.HeightM(), 50.0);
  EXPECT_LE(floor.value().sensors.lidar.max_range_m, 30.0);
  ASSERT_FALSE(floor.value().routes.empty());
  for (const std::vector<Eigen::Vector2d>& route : floor.value().routes) {
    double length = 0.0;
    Eigen::Vector2d at = floor.value().robot.start.Translation();
    for (const Eigen::Vector2d& p : route) {
      length += (p - at).norm();
      at = p;
    }
    EXPECT_GE(length, 300.0);
  }
}

}  // namespace
}  // namespace contextslam::eval
