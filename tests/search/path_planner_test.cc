#include "search/path_planner.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/search/room_raster.h"

namespace contextslam::search {
namespace {

// A 6 x 4 m room at 5 cm split by a wall at x = 3 m, with a 1 m gap at y in [2.5, 3.5).
GridRaster RoomWithGap() {
  GridRaster raster = testing::Room(80, 120);
  testing::Fill(&raster, 0, 59, 50, 2, kOccupied);
  testing::Fill(&raster, 70, 59, 10, 2, kOccupied);
  return raster;
}

// Options whose wall-time safety net cannot bind even in a sanitized build, so that the
// iteration count alone ends sampling and the plans repeat exactly.
PlannerOptions Options(const std::string& planner = "informed-rrtstar", std::uint32_t seed = 1) {
  PlannerOptions options;
  options.planner = planner;
  options.seed = seed;
  options.max_time_s = 30.0;
  return options;
}

const Eigen::Vector2d kStart(1.0, 1.0);
const Eigen::Vector2d kGoal(5.0, 1.0);

// Every point of every segment, 5 mm apart, keeps the robot's clearance.
void ExpectClearEverywhere(const TraversabilityMap& map, const Path& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
      ASSERT_GE(map.ClearanceM(p), map.required_clearance_m()) << "segment " << i << " at " << p.transpose();
    }
  }
}

// The waypoints, exactly, one per line.
std::string Format(const Path& path) {
  std::ostringstream out;
  out.precision(17);
  for (const Eigen::Vector2d& p : path) out << "PLAN " << p.x() << ' ' << p.y() << '\n';
  return out.str();
}

// The point 'distance_m' along 'path' from its start.
Eigen::Vector2d PointAlong(const Path& path, double distance_m) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double length = (path[i] - path[i - 1]).norm();
    if (distance_m <= length) return path[i - 1] + (path[i] - path[i - 1]) * (distance_m / length);
    distance_m -= length;
  }
  return path.back();
}

class PathPlannerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PathPlannerTest, PathGoesThroughTheGapAndKeepsClearance) {
  const TraversabilityMap map(RoomWithGap());
  const PlannerOptions options = Options(GetParam());
  const std::optional<Path> path = PlanPath(map, kStart, kGoal, options);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->size(), 3u);  // the straight line is blocked
  EXPECT_TRUE(path->front().isApprox(kStart, 1e-12));
  EXPECT_LE((path->back() - kGoal).norm(), options.goal_tolerance_m);
  ExpectClearEverywhere(map, *path);
  const std::optional<Path> again = PlanPath(map, kStart, kGoal, options);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(Format(*path), Format(*again));  // the same seed, the same path
}

INSTANTIATE_TEST_SUITE_P(Planners, PathPlannerTest, ::testing::Values("informed-rrtstar", "rrtstar", "prmstar"));

TEST(PathPlannerDeterminismTest, SameSeedSamePathDifferentSeedOtherPath) {
  const TraversabilityMap map(RoomWithGap());
  const std::optional<Path> first = PlanPath(map, kStart, kGoal, Options("informed-rrtstar", 7));
  const std::optional<Path> other = PlanPath(map, kStart, kGoal, Options("informed-rrtstar", 8));
  const std::optional<Path> again = PlanPath(map, kStart, kGoal, Options("informed-rrtstar", 7));
  ASSERT_TRUE(first && other && again);
  EXPECT_EQ(Format(*first), Format(*again));
  EXPECT_NE(Format(*first), Format(*other));
}

// Prints the seed-7 path for SamePathInAnotherProcess, which runs this test in a new process.
TEST(PathPlannerDeterminismTest, PrintPathForAnotherProcess) {
  if (std::getenv("CONTEXTSLAM_PRINT_PLAN") == nullptr) GTEST_SKIP() << "run by SamePathInAnotherProcess only";
  const std::optional<Path> path =
      PlanPath(TraversabilityMap(RoomWithGap()), kStart, kGoal, Options("informed-rrtstar", 7));
  ASSERT_TRUE(path.has_value());
  std::fputs(Format(*path).c_str(), stdout);
}

TEST(PathPlannerDeterminismTest, SamePathInAnotherProcess) {
  // A different plan first, so that this process's OMPL state has moved on.
  ASSERT_TRUE(PlanPath(TraversabilityMap(RoomWithGap()), kStart, kGoal, Options("rrtstar", 7)).has_value());
  const std::optional<Path> here =
      PlanPath(TraversabilityMap(RoomWithGap()), kStart, kGoal, Options("informed-rrtstar", 7));
  ASSERT_TRUE(here.has_value());

  const std::string command = "CONTEXTSLAM_PRINT_PLAN=1 '" + std::filesystem::read_symlink("/proc/self/exe").string() +
                              "' --gtest_filter=PathPlannerDeterminismTest.PrintPathForAnotherProcess";
  FILE* child = popen(command.c_str(), "r");
  ASSERT_NE(child, nullptr);
  std::string there;
  char line[256];
  while (std::fgets(line, sizeof(line), child) != nullptr) {
    if (std::string(line).rfind("PLAN ", 0) == 0) there += line;
  }
  ASSERT_EQ(pclose(child), 0);
  EXPECT_EQ(Format(*here), there);
}

TEST(PathPlannerTest, NoPathToAnEnclosedGoal) {
  GridRaster raster = RoomWithGap();
  testing::Fill(&raster, 10, 90, 21, 21, kOccupied);  // a closed box around the goal
  testing::Fill(&raster, 11, 91, 19, 19, kFree);
  const TraversabilityMap map(raster);
  ASSERT_TRUE(map.IsTraversable(kGoal));
  EXPECT_FALSE(PlanPath(map, kStart, kGoal, Options()).has_value());
}

TEST(PathPlannerTest, StartInTheWallMovesOffItAndOneFarOutsideHasNoPath) {
  const TraversabilityMap map(RoomWithGap());
  const std::optional<Path> path = PlanPath(map, {0.1, 1.0}, kGoal, Options());  // in the wall's inflation
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(map.IsTraversable(path->front()));
  EXPECT_LT((path->front() - Eigen::Vector2d(0.1, 1.0)).norm(), 0.5);
  EXPECT_FALSE(PlanPath(map, {-1.0, 1.0}, kGoal, Options()).has_value());  // 1 m outside the map
}

TEST(PathPlannerTest, PersonOnThePathBlocksItAndTheReplanAvoidsThem) {
  const GridRaster raster = RoomWithGap();
  const TraversabilityMap map(raster);
  const std::optional<Path> path = PlanPath(map, kStart, kGoal, Options());
  ASSERT_TRUE(path.has_value());
  EXPECT_FALSE(PathBlocked(map, *path, 0));

  // A person, 0.4 m across, steps onto the path 1 m from the start.
  GridRaster crowded = raster;
  int row = 0, col = 0;
  crowded.ToPixel(PointAlong(*path, 1.0), &row, &col);
  testing::Fill(&crowded, row - 4, col - 4, 8, 8, kOccupied);
  const TraversabilityMap crowded_map(crowded);
  EXPECT_TRUE(PathBlocked(crowded_map, *path, 0));
  EXPECT_FALSE(PathBlocked(crowded_map, *path, path->size() - 1));  // the last waypoint is far away

  const std::optional<Path> replanned = PlanPath(crowded_map, kStart, kGoal, Options());
  ASSERT_TRUE(replanned.has_value());
  EXPECT_FALSE(PathBlocked(crowded_map, *replanned, 0));
  ExpectClearEverywhere(crowded_map, *replanned);
}

TEST(PathPlannerTest, StraightLineWhenNothingIsInTheWay) {
  const TraversabilityMap map(testing::Room(80, 120));
  const std::optional<Path> path = PlanPath(map, kStart, kGoal, Options());
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 2u);
  EXPECT_TRUE(path->back().isApprox(kGoal));
}

}  // namespace
}  // namespace contextslam::search
