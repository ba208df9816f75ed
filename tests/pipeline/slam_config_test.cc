#include "pipeline/slam_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::pipeline {
namespace {

using ::testing::HasSubstr;

TEST(SlamConfigTest, PrintedConfigurationReadsBackUnchanged) {
  SlamConfig changed;
  changed.grid.resolution_m = 0.1;
  changed.log.skip_bad_lines = true;
  changed.map_image.margin_cells = 3;
  testing::TempDir dir;
  const std::string path = dir.Write("c.yaml", SlamConfigToYaml(changed));
  auto loaded = LoadSlamConfig(path, SlamConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_EQ(SlamConfigToYaml(loaded.value()), SlamConfigToYaml(changed));
  EXPECT_DOUBLE_EQ(loaded.value().grid.resolution_m, 0.1);
}

TEST(SlamConfigTest, OverridesOnlyTheKeysGiven) {
  testing::TempDir dir;
  auto loaded = LoadSlamConfig(dir.Write("c.yaml", "grid:\n  resolution_m: 0.025\n"), SlamConfig{});
  ASSERT_TRUE(loaded.ok());
  EXPECT_DOUBLE_EQ(loaded.value().grid.resolution_m, 0.025);
  EXPECT_DOUBLE_EQ(loaded.value().log.reorder_window_s, 2.0);
}

TEST(SlamConfigTest, RejectsUnknownKeysByNameWithTheirLine) {
  testing::TempDir dir;
  auto key = LoadSlamConfig(dir.Write("c.yaml", "grid:\n  resolution_m: 0.1\n  resolutoin: 3\n"), SlamConfig{});
  ASSERT_FALSE(key.ok());
  EXPECT_EQ(key.error().line, 3u);
  EXPECT_THAT(key.error().reason, HasSubstr("'grid.resolutoin'"));
  auto section = LoadSlamConfig(dir.Write("s.yaml", "particles:\n  count: 3\n"), SlamConfig{});
  ASSERT_FALSE(section.ok());
  EXPECT_THAT(section.error().reason, HasSubstr("section 'particles'"));
}

TEST(SlamConfigTest, RejectsWrongTypesAndInvalidValues) {
  testing::TempDir dir;
  auto type = LoadSlamConfig(dir.Write("t.yaml", "log:\n  strict: maybe\n"), SlamConfig{});
  ASSERT_FALSE(type.ok());
  EXPECT_EQ(type.error().line, 2u);
  EXPECT_THAT(type.error().reason, HasSubstr("wrong type: 'maybe'"));
  auto value = LoadSlamConfig(dir.Write("v.yaml", "grid:\n  resolution_m: -0.05\n"), SlamConfig{});
  ASSERT_FALSE(value.ok());
  EXPECT_THAT(value.error().reason, HasSubstr("resolution_m must be positive"));
  auto step = LoadSlamConfig(dir.Write("s.yaml", "refinement:\n  angular_step_rad: 0\n"), SlamConfig{});
  ASSERT_FALSE(step.ok());
  EXPECT_THAT(step.error().reason, HasSubstr("refinement steps must be positive"));
  auto syntax = LoadSlamConfig(dir.Write("y.yaml", "grid: [unclosed\n"), SlamConfig{});
  ASSERT_FALSE(syntax.ok());
  EXPECT_THAT(syntax.error().reason, HasSubstr("not valid YAML"));
}

TEST(SlamConfigTest, ReadsAndChecksTheOdometryEdges) {
  testing::TempDir dir;
  auto off = LoadSlamConfig(dir.Write("o.yaml", "graph:\n  odometry_edges: false\n  odometry_sigma_xy_per_m: 0.1\n"),
                            SlamConfig{});
  ASSERT_TRUE(off.ok()) << off.error().ToString();
  EXPECT_FALSE(off.value().backend.odometry_edges);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry.sigma_xy_per_m, 0.1);
  auto zero = LoadSlamConfig(dir.Write("z.yaml", "graph:\n  odometry_sigma_yaw_rad: 0\n"), SlamConfig{});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().reason, HasSubstr("graph.odometry_sigma_* must be positive"));
  auto floor = LoadSlamConfig(dir.Write("f.yaml", "graph:\n  degenerate_match_floor: 0.5\n"), SlamConfig{});
  ASSERT_TRUE(floor.ok()) << floor.error().ToString();
  EXPECT_DOUBLE_EQ(floor.value().backend.degenerate_match_floor, 0.5);
  auto above = LoadSlamConfig(dir.Write("a.yaml", "graph:\n  degenerate_match_floor: 1.5\n"), SlamConfig{});
  ASSERT_FALSE(above.ok());
  EXPECT_THAT(above.error().reason, HasSubstr("degenerate_match_floor must lie in (0, 1]"));
}

TEST(SlamConfigTest, ReadsAndChecksTheFusedMapsSolverToleranceAndRecovery) {
  testing::TempDir dir;
  auto loose = LoadSlamConfig(dir.Write("l.yaml", "fused_map:\n  function_tolerance: 0.01\n"), SlamConfig{});
  ASSERT_TRUE(loose.ok()) << loose.error().ToString();
  EXPECT_DOUBLE_EQ(loose.value().fused_map.refinement.function_tolerance, 0.01);
  auto zero = LoadSlamConfig(dir.Write("z.yaml", "fused_map:\n  function_tolerance: 0\n"), SlamConfig{});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().reason, HasSubstr("function_tolerance must be positive"));
  auto recovery =
      LoadSlamConfig(dir.Write("r.yaml", "fused_map:\n  recovery_below: 0\n  recovery_window_m: 0.3\n"), SlamConfig{});
  ASSERT_TRUE(recovery.ok()) << recovery.error().ToString();
  EXPECT_DOUBLE_EQ(recovery.value().fused_map.refinement.recovery_below, 0.0);
  EXPECT_DOUBLE_EQ(recovery.value().fused_map.refinement.recovery_search.window_m, 0.3);
  auto above_one = LoadSlamConfig(dir.Write("a.yaml", "fused_map:\n  recovery_below: 1.5\n"), SlamConfig{});
  ASSERT_FALSE(above_one.ok());
  EXPECT_THAT(above_one.error().reason, HasSubstr("recovery_below must lie in [0, 1]"));
}

TEST(SlamConfigTest, ReadsWhichScansMakeTheSubmaps) {
  testing::TempDir dir;
  auto keyframes =
      LoadSlamConfig(dir.Write("s.yaml", "scan_closures:\n  submap_keyframe_scans_only: true\n"), SlamConfig{});
  ASSERT_TRUE(keyframes.ok()) << keyframes.error().ToString();
  EXPECT_TRUE(keyframes.value().backend.submaps.keyframe_scans_only);
  EXPECT_FALSE(SlamConfig{}.backend.submaps.keyframe_scans_only);
}

TEST(SlamConfigTest, ReadsAndChecksTheOdometryCalibration) {
  testing::TempDir dir;
  auto off = LoadSlamConfig(dir.Write("o.yaml",
                                      "graph:\n  calibrate_odometry: false\n  odometry_scale_min: 0.5\n"
                                      "  odometry_scale_max: 2\n"),
                            SlamConfig{});
  ASSERT_TRUE(off.ok()) << off.error().ToString();
  EXPECT_FALSE(off.value().backend.calibrate_odometry);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry_scale_min, 0.5);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry_scale_max, 2.0);
  auto crossed =
      LoadSlamConfig(dir.Write("x.yaml", "graph:\n  odometry_scale_min: 3\n  odometry_scale_max: 2\n"), SlamConfig{});
  ASSERT_FALSE(crossed.ok());
  EXPECT_THAT(crossed.error().reason,
              HasSubstr("odometry_scale_min must be positive and not above odometry_scale_max"));
}

TEST(SlamConfigTest, ReadsAndChecksTheScanClosuresWidenedWindow) {
  testing::TempDir dir;
  auto wide = LoadSlamConfig(dir.Write("w.yaml",
                                       "scan_closures:\n  drift_m_per_m: 0.03\n  max_window_rad: 0.3\n"
                                       "  wide_cells: 8\n  wide_min_score: 0.9\n"
                                       "  drift_through_closures: false\n  widen_after_m: 15\n"),
                             SlamConfig{});
  ASSERT_TRUE(wide.ok()) << wide.error().ToString();
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.drift_m_per_m, 0.03);
  EXPECT_FALSE(wide.value().backend.scan_closures.drift_through_closures);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.widen_after_m, 15.0);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.max_window_rad, 0.3);
  EXPECT_EQ(wide.value().backend.scan_closures.wide_cells, 8);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.wide_min_score, 0.9);
  auto negative = LoadSlamConfig(dir.Write("n.yaml", "scan_closures:\n  drift_rad_per_m: -0.1\n"), SlamConfig{});
  ASSERT_FALSE(negative.ok());
  EXPECT_THAT(negative.error().reason, HasSubstr("must not be negative"));
  auto negative_after = LoadSlamConfig(dir.Write("a.yaml", "scan_closures:\n  widen_after_m: -1\n"), SlamConfig{});
  ASSERT_FALSE(negative_after.ok());
  EXPECT_THAT(negative_after.error().reason, HasSubstr("must not be negative"));
  auto no_cells = LoadSlamConfig(dir.Write("c.yaml", "scan_closures:\n  wide_candidates: 0\n"), SlamConfig{});
  ASSERT_FALSE(no_cells.ok());
  EXPECT_THAT(no_cells.error().reason,
              HasSubstr("wide_cells, wide_candidates and wide_keyframe_stride must be at least 1"));
}

}  // namespace
}  // namespace contextslam::pipeline
