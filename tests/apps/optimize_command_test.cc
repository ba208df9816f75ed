// End-to-end: `contextslam optimize` as a user runs it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "backend/g2o_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;

using testing::RunContextslam;
using testing::RunResult;

// A square loop with sides of 2 m, turning left 90° at each corner: the truth is (0, 0, 0),
// (2, 0, 90°), (2, 2, 180°), (0, 2, -90°). The vertices start as drifted dead reckoning would
// leave them; the odometry and loop-closure edges hold the true relative poses.
const char kNoisySquare[] =
    "# noisy square\n"
    "VERTEX_SE2 0 0 0 0\n"
    "VERTEX_SE2 1 2.1 0.15 1.67\n"
    "VERTEX_SE2 2 2.3 2.2 -2.99\n"
    "VERTEX_SE2 3 0.2 2.3 -1.37\n"
    "EDGE_SE2 0 1 2 0 1.5707963267948966 100 0 0 100 0 400\n"
    "EDGE_SE2 1 2 2 0 1.5707963267948966 100 0 0 100 0 400\n"
    "EDGE_SE2 2 3 2 0 1.5707963267948966 100 0 0 100 0 400\n"
    "EDGE_SE2 3 0 2 0 1.5707963267948966 100 0 0 100 0 400\n";

TEST(OptimizeCommandTest, NoisySquareComesOutAtTheTruth) {
  testing::TempDir dir;
  const std::string input = dir.Write("square.g2o", kNoisySquare);
  const std::string output = dir.File("optimized.g2o");
  const RunResult run = RunContextslam("optimize " + input + " -o " + output + " --max-iterations 50");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("iterations: "));
  EXPECT_THAT(run.output, HasSubstr("initial cost: "));
  EXPECT_THAT(run.output, HasSubstr("final cost: "));
  EXPECT_THAT(run.output, HasSubstr("time: "));

  const auto graph = backend::ReadG2o(output);
  ASSERT_TRUE(graph.ok()) << graph.error().ToString();
  const double truth[4][3] = {{0, 0, 0}, {2, 0, M_PI / 2}, {2, 2, M_PI}, {0, 2, -M_PI / 2}};
  ASSERT_EQ(graph.value().poses.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const backend::Se2Vertex& v = graph.value().poses[i];
    EXPECT_EQ(v.id, i);
    EXPECT_NEAR(v.x_m, truth[i][0], 1e-4) << "pose " << i;
    EXPECT_NEAR(v.y_m, truth[i][1], 1e-4) << "pose " << i;
    EXPECT_NEAR(std::remainder(v.yaw_rad - truth[i][2], 2 * M_PI), 0.0, 1e-4) << "pose " << i;
  }
  EXPECT_EQ(graph.value().pose_edges.size(), 4u);
}

TEST(OptimizeCommandTest, BadLineFailsWithFileLineAndReasonAndWritesNothing) {
  testing::TempDir dir;
  const std::string input = dir.Write("bad.g2o", "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 nan 0 0\n");
  const std::string output = dir.File("out.g2o");
  const RunResult run = RunContextslam("optimize " + input + " -o " + output);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr(input + ":2: x is nan, not a finite number"));
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(OptimizeCommandTest, EdgeToAMissingVertexFailsNamingIt) {
  testing::TempDir dir;
  const std::string input = dir.Write("missing.g2o", "VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 5 1 0 0 1 0 0 1 0 1\n");
  const RunResult run = RunContextslam("optimize " + input + " -o " + dir.File("out.g2o"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr(input + ":2: EDGE_SE2 0 5 names vertex 5, which is not defined"));
}

TEST(OptimizeCommandTest, UnknownRobustLossIsRejected) {
  testing::TempDir dir;
  const std::string input = dir.Write("square.g2o", kNoisySquare);
  const RunResult run = RunContextslam("optimize " + input + " -o " + dir.File("out.g2o") + " --robust tukey");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("tukey"));
}

// A graph without edges has nothing to optimize, and a robust scale of 1e-300 gives a NaN cost:
// both are errors, not "iterations: -2" or "cost: -nan" with exit 0.
TEST(OptimizeCommandTest, EdgelessGraphsAndAbsurdRobustScalesAreErrors) {
  testing::TempDir dir;
  const std::string output = dir.File("out.g2o");
  const RunResult edgeless =
      RunContextslam("optimize " + dir.Write("v.g2o", "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n") + " -o " + output);
  EXPECT_NE(edgeless.exit_code, 0);
  EXPECT_THAT(edgeless.output, HasSubstr("holds no edge"));
  const RunResult empty = RunContextslam("optimize " + dir.Write("e.g2o", "") + " -o " + output);
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_THAT(empty.output, HasSubstr("holds no vertex"));
  const RunResult scale = RunContextslam("optimize " + dir.Write("s.g2o", kNoisySquare) + " -o " + output +
                                         " --robust cauchy --robust-scale 1e-300");
  EXPECT_NE(scale.exit_code, 0);
  EXPECT_THAT(scale.output, HasSubstr("robust_scale must be in 0.001..1000"));
  EXPECT_FALSE(std::filesystem::exists(output));
}

}  // namespace
}  // namespace contextslam::apps
