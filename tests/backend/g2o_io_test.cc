// Reading and writing g2o text.
#include "backend/g2o_io.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::backend {
namespace {

using ::testing::HasSubstr;

const char kGraph[] =
    "# a triangle of poses and one landmark\n"
    "VERTEX_SE2 0 0 0 0\n"
    "VERTEX_SE2 1 1.5 -0.25 1.5707963267948966   # trailing comment\n"
    "VERTEX_SE2 2 1 1 3.1\n"
    "\n"
    "VERTEX_XY 7 2 3.5\n"
    "EDGE_SE2 0 1 1.5 -0.25 1.57 100 2 3 200 4 1000\n"
    "EDGE_SE2 1 2 1 0.5 1.5 50 0 0 50 0 500\n"
    "EDGE_SE2_XY 0 7 2 3.5 10 1 20\n"
    "FIX 0\n";

TEST(G2oIoTest, ReadsEveryElementWithTheUpperTriangleMirrored) {
  const auto graph = ParseG2o(kGraph, "g.g2o");
  ASSERT_TRUE(graph.ok()) << graph.error().ToString();
  const PoseGraph& g = graph.value();
  ASSERT_EQ(g.poses.size(), 3u);
  EXPECT_EQ(g.poses[1].id, 1);
  EXPECT_EQ(g.poses[1].x_m, 1.5);
  EXPECT_EQ(g.poses[1].y_m, -0.25);
  EXPECT_EQ(g.poses[1].yaw_rad, 1.5707963267948966);
  ASSERT_EQ(g.landmarks.size(), 1u);
  EXPECT_EQ(g.landmarks[0].id, 7);
  EXPECT_EQ(g.landmarks[0].y_m, 3.5);
  ASSERT_EQ(g.pose_edges.size(), 2u);
  const Se2Edge& e = g.pose_edges[0];
  EXPECT_EQ(e.from_id, 0);
  EXPECT_EQ(e.to_id, 1);
  EXPECT_EQ(e.dyaw_rad, 1.57);
  Eigen::Matrix3d expected;
  expected << 100, 2, 3, 2, 200, 4, 3, 4, 1000;
  EXPECT_EQ(e.information, expected);
  ASSERT_EQ(g.landmark_edges.size(), 1u);
  EXPECT_EQ(g.landmark_edges[0].pose_id, 0);
  EXPECT_EQ(g.landmark_edges[0].landmark_id, 7);
  EXPECT_EQ(g.landmark_edges[0].x_m, 2.0);
  Eigen::Matrix2d expected2;
  expected2 << 10, 1, 1, 20;
  EXPECT_EQ(g.landmark_edges[0].information, expected2);
  EXPECT_EQ(g.fixed_ids, std::set<int>{0});
}

TEST(G2oIoTest, WriteThenReadGivesTheSameGraph) {
  PoseGraph g = ParseG2o(kGraph, "g.g2o").value();
  // Numbers that need all 17 digits, and tiny and huge ones.
  g.poses[2].x_m = 0.1 + 0.2;
  g.poses[2].yaw_rad = -M_PI;
  g.landmarks[0].x_m = 1e-300;
  g.pose_edges[1].information(2, 2) = 1.0 / 3.0e10;
  testing::TempDir dir;
  const std::string path = dir.File("out.g2o");
  ASSERT_TRUE(WriteG2o(path, g).ok());
  const auto back = ReadG2o(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  const PoseGraph& h = back.value();
  ASSERT_EQ(h.poses.size(), g.poses.size());
  for (std::size_t i = 0; i < g.poses.size(); ++i) {
    EXPECT_EQ(h.poses[i].id, g.poses[i].id);
    EXPECT_EQ(h.poses[i].x_m, g.poses[i].x_m);
    EXPECT_EQ(h.poses[i].y_m, g.poses[i].y_m);
    EXPECT_EQ(h.poses[i].yaw_rad, g.poses[i].yaw_rad);
  }
  ASSERT_EQ(h.landmarks.size(), 1u);
  EXPECT_EQ(h.landmarks[0].x_m, 1e-300);
  ASSERT_EQ(h.pose_edges.size(), g.pose_edges.size());
  for (std::size_t i = 0; i < g.pose_edges.size(); ++i) {
    EXPECT_EQ(h.pose_edges[i].from_id, g.pose_edges[i].from_id);
    EXPECT_EQ(h.pose_edges[i].to_id, g.pose_edges[i].to_id);
    EXPECT_EQ(h.pose_edges[i].dx_m, g.pose_edges[i].dx_m);
    EXPECT_EQ(h.pose_edges[i].dy_m, g.pose_edges[i].dy_m);
    EXPECT_EQ(h.pose_edges[i].dyaw_rad, g.pose_edges[i].dyaw_rad);
    EXPECT_EQ(h.pose_edges[i].information, g.pose_edges[i].information);
  }
  ASSERT_EQ(h.landmark_edges.size(), 1u);
  EXPECT_EQ(h.landmark_edges[0].information, g.landmark_edges[0].information);
  EXPECT_EQ(h.fixed_ids, g.fixed_ids);
  // Shortest round-trip form: 0.1 + 0.2 needs 17 digits, 1.5 only two.
  EXPECT_THAT(FormatG2o(g), HasSubstr("VERTEX_SE2 2 0.30000000000000004 1 -3.141592653589793\n"));
  EXPECT_THAT(FormatG2o(g), HasSubstr("VERTEX_SE2 1 1.5 -0.25 1.5707963267948966\n"));
}

// The error ParseG2o gives for 'text', as "file:line: reason".
std::string ErrorFor(const std::string& text) {
  const auto graph = ParseG2o(text, "bad.g2o");
  return graph.ok() ? "(no error)" : graph.error().ToString();
}

TEST(G2oIoTest, BadLinesAreErrorsWithFileLineAndReason) {
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nVERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\n"),
            "bad.g2o:2: unknown tag 'VERTEX_SE3:QUAT' (known: VERTEX_SE2, VERTEX_XY, EDGE_SE2, EDGE_SE2_XY, FIX)");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 nan 0\n"), "bad.g2o:1: y is nan, not a finite number");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0\n"), "bad.g2o:1: VERTEX_SE2 is missing theta");
  EXPECT_THAT(ErrorFor("VERTEX_SE2 0 0 0 0 5\n"), HasSubstr("bad.g2o:1: unexpected extra field '5'"));
  EXPECT_EQ(ErrorFor("VERTEX_XY 3 1 x\n"), "bad.g2o:1: y 'x' is not a number");
  EXPECT_EQ(ErrorFor("VERTEX_XY 1.5 1 2\n"), "bad.g2o:1: id '1.5' is not an integer id");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nVERTEX_XY 0 1 1\n"), "bad.g2o:2: duplicate vertex id 0");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n"),
            "bad.g2o:2: EDGE_SE2 0 1 names vertex 1, which is not defined");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 -1 0 1\n"),
            "bad.g2o:3: EDGE_SE2 information matrix is not positive definite");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2_XY 0 1 1 0 1 0 1\n"),
            "bad.g2o:3: EDGE_SE2_XY 0 1 needs vertex 1 to be a VERTEX_XY");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nFIX 4\n"), "bad.g2o:2: FIX names vertex 4, which is not defined");
  EXPECT_EQ(ErrorFor("VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 0 1 0 0 1 0 0 1 0 1\n"),
            "bad.g2o:2: EDGE_SE2 joins vertex 0 to itself");
  EXPECT_EQ(ErrorFor(""), "bad.g2o: holds no vertex (VERTEX_SE2 or VERTEX_XY)");
  EXPECT_EQ(ErrorFor("# only a comment\n"), "bad.g2o: holds no vertex (VERTEX_SE2 or VERTEX_XY)");
  // An edge may come before its vertices.
  EXPECT_EQ(ErrorFor("EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nVERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n"), "(no error)");
}

TEST(G2oIoTest, MissingFileIsAnError) {
  const auto graph = ReadG2o("/nonexistent/graph.g2o");
  ASSERT_FALSE(graph.ok());
  EXPECT_THAT(graph.error().ToString(), HasSubstr("/nonexistent/graph.g2o"));
}

}  // namespace
}  // namespace contextslam::backend
