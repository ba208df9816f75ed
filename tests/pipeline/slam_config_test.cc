#include "pipeline/slam_config.h"

#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::pipeline {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(SlamConfigTest, PrintedConfigurationReadsBackUnchanged) {
  SlamConfig changed;
  changed.grid.resolution_m = 0.1;
  changed.log.skip_bad_lines = true;
  changed.map_image.margin_cells = 3;
  changed.rbpf.matcher.kernel_size = 2;
  changed.rbpf.context.noise.sigma_range_m = 0.07;
  changed.backend.solver.robust_loss = backend::RobustLoss::kHuber;
  changed.backend.solver.max_iterations = 42;
  changed.backend.scan_closures.search.window_m = 1.0 / 3.0;
  changed.backend.online_resolve_every_keyframes = 7;
  changed.backend.online_odometry_edges = !SlamConfig{}.backend.online_odometry_edges;
  changed.fused_map.refinement.function_tolerance = 1e-7;
  changed.fused_map.refinement.recovery_search.min_known_fraction = 0.45;
  changed.smooth_refinement = false;
  testing::TempDir dir;
  const std::string path = dir.Write("c.yaml", SlamConfigToYaml(changed));
  auto loaded = LoadSlamConfig(path, SlamConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_EQ(SlamConfigToYaml(loaded.value()), SlamConfigToYaml(changed));
  EXPECT_EQ(SlamConfigToJson(loaded.value()), SlamConfigToJson(changed));
  const SlamConfig& c = loaded.value();
  EXPECT_EQ(c.grid.resolution_m, 0.1);
  EXPECT_EQ(c.rbpf.matcher.kernel_size, 2);
  EXPECT_EQ(c.rbpf.context.noise.sigma_range_m, 0.07);
  EXPECT_EQ(c.backend.solver.robust_loss, backend::RobustLoss::kHuber);
  EXPECT_EQ(c.backend.solver.max_iterations, 42);
  EXPECT_EQ(c.backend.scan_closures.search.window_m, 1.0 / 3.0);  // exactly: shortest round-trip digits
  EXPECT_EQ(c.backend.online_resolve_every_keyframes, 7);
  EXPECT_EQ(c.backend.online_odometry_edges, changed.backend.online_odometry_edges);
  EXPECT_EQ(c.fused_map.refinement.function_tolerance, 1e-7);
  EXPECT_EQ(c.fused_map.refinement.recovery_search.min_known_fraction, 0.45);
  EXPECT_FALSE(c.smooth_refinement);
  EXPECT_TRUE(c.log.skip_bad_lines);
}

TEST(SlamConfigTest, PrintsNestedKeysWithShortestNumbers) {
  const std::string yaml = SlamConfigToYaml(SlamConfig{});
  EXPECT_THAT(yaml, HasSubstr("grid:\n  resolution_m: 0.05\n"));
  EXPECT_THAT(yaml, HasSubstr("backend:\n"));
  EXPECT_THAT(yaml, HasSubstr("\n  solver:\n    max_iterations: 100\n    robust_loss: cauchy\n"));
  EXPECT_THAT(yaml, HasSubstr("\n    search:\n      window_m: 0.3\n"));
  EXPECT_THAT(yaml, HasSubstr("log:\n  laser:\n    max_range_m: 0.0\n"));
  EXPECT_THAT(yaml, HasSubstr("insertion:\n  max_usable_range_m: 30.0\n"));
  EXPECT_THAT(yaml, HasSubstr("function_tolerance: 0.001\n"));
  EXPECT_THAT(yaml, HasSubstr("online_resolve_every_keyframes: 10\n"));
  EXPECT_THAT(yaml, Not(HasSubstr("0000000")));
  EXPECT_THAT(yaml, Not(HasSubstr("9999999")));
  // What the session sets itself is not configurable.
  EXPECT_THAT(yaml, Not(::testing::ContainsRegex("(^|\n) *threads:")));
  EXPECT_THAT(yaml, Not(HasSubstr("seed")));
  EXPECT_THAT(yaml, Not(HasSubstr("use_context")));
  EXPECT_THAT(yaml, Not(HasSubstr("context_noise")));
}

TEST(SlamConfigTest, ReportJsonNestsLikeTheYaml) {
  const nlohmann::json json = SlamConfigToJson(SlamConfig{});
  EXPECT_EQ(json["backend"]["solver"]["robust_loss"], "cauchy");
  EXPECT_EQ(json["backend"]["solver"]["max_iterations"], 100);
  EXPECT_DOUBLE_EQ(json["rbpf"]["context"]["noise"]["sigma_range_m"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(json["backend"]["scan_closures"]["search"]["window_m"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(json["insertion"]["max_usable_range_m"].get<double>(), 30.0);
  EXPECT_TRUE(json["fused_map"]["refinement"]["enabled"].get<bool>());
  EXPECT_TRUE(json["smooth_refinement"].get<bool>());
}

TEST(SlamConfigTest, OverridesOnlyTheKeysGiven) {
  testing::TempDir dir;
  auto loaded = LoadSlamConfig(dir.Write("c.yaml",
                                         "grid:\n  resolution_m: 0.025\n"
                                         "backend:\n  solver:\n    robust_loss: none\n    max_iterations: 20\n"),
                               SlamConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_DOUBLE_EQ(loaded.value().grid.resolution_m, 0.025);
  EXPECT_EQ(loaded.value().backend.solver.robust_loss, backend::RobustLoss::kNone);
  EXPECT_EQ(loaded.value().backend.solver.max_iterations, 20);
  EXPECT_DOUBLE_EQ(loaded.value().backend.solver.robust_scale, 1.0);
  EXPECT_DOUBLE_EQ(loaded.value().log.reorder_window_s, 2.0);
  EXPECT_EQ(SlamConfig{}.backend.solver.robust_loss, backend::RobustLoss::kCauchy);
}

TEST(SlamConfigTest, TheMatcherDropsTheBeamsInsertionDrops) {
  testing::TempDir dir;
  auto loaded = LoadSlamConfig(dir.Write("w.yaml", "insertion:\n  min_static_weight: 0.3\n"), SlamConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_DOUBLE_EQ(loaded.value().insertion.min_static_weight, 0.3);
  EXPECT_DOUBLE_EQ(loaded.value().rbpf.matcher.min_static_weight, 0.3);
  EXPECT_DOUBLE_EQ(SlamConfig{}.rbpf.matcher.min_static_weight, SlamConfig{}.insertion.min_static_weight);
}

TEST(SlamConfigTest, RejectsUnknownKeysByTheirDottedPathAndLine) {
  testing::TempDir dir;
  auto key = LoadSlamConfig(dir.Write("c.yaml", "grid:\n  resolution_m: 0.1\n  resolutoin: 3\n"), SlamConfig{});
  ASSERT_FALSE(key.ok());
  EXPECT_EQ(key.error().line, 3u);
  EXPECT_THAT(key.error().reason, HasSubstr("unknown configuration key 'grid.resolutoin'"));
  auto section = LoadSlamConfig(dir.Write("s.yaml", "particles:\n  count: 3\n"), SlamConfig{});
  ASSERT_FALSE(section.ok());
  EXPECT_THAT(section.error().reason, HasSubstr("section 'particles'"));
  auto nested = LoadSlamConfig(
      dir.Write("n.yaml", "backend:\n  odometry_edges: true\n  solver:\n    max_iteration: 5\n"), SlamConfig{});
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.error().line, 4u);
  EXPECT_THAT(nested.error().reason, HasSubstr("unknown configuration key 'backend.solver.max_iteration'"));
  auto nested_section =
      LoadSlamConfig(dir.Write("m.yaml", "rbpf:\n  particles: 5\n  matchr:\n    kernel_size: 1\n"), SlamConfig{});
  ASSERT_FALSE(nested_section.ok());
  EXPECT_EQ(nested_section.error().line, 3u);
  EXPECT_THAT(nested_section.error().reason, HasSubstr("unknown configuration section 'rbpf.matchr'"));
  // The old flat keys are gone.
  auto old = LoadSlamConfig(dir.Write("o.yaml", "graph:\n  final_iterations: 5\n"), SlamConfig{});
  ASSERT_FALSE(old.ok());
  EXPECT_THAT(old.error().reason, HasSubstr("section 'graph'"));
  auto old_key = LoadSlamConfig(dir.Write("k.yaml", "matcher:\n  kernel_size: 1\n"), SlamConfig{});
  ASSERT_FALSE(old_key.ok());
  EXPECT_THAT(old_key.error().reason, HasSubstr("'matcher'"));
}

TEST(SlamConfigTest, RejectsAValueWhereASectionIsExpected) {
  testing::TempDir dir;
  auto scalar = LoadSlamConfig(dir.Write("s.yaml", "backend:\n  solver: 5\n"), SlamConfig{});
  ASSERT_FALSE(scalar.ok());
  EXPECT_EQ(scalar.error().line, 2u);
  EXPECT_THAT(scalar.error().reason, HasSubstr("section 'backend.solver' must be a map"));
  auto top = LoadSlamConfig(dir.Write("t.yaml", "rbpf: 30\n"), SlamConfig{});
  ASSERT_FALSE(top.ok());
  EXPECT_THAT(top.error().reason, HasSubstr("section 'rbpf' must be a map"));
  auto root = LoadSlamConfig(dir.Write("r.yaml", "- grid\n"), SlamConfig{});
  ASSERT_FALSE(root.ok());
  EXPECT_THAT(root.error().reason, HasSubstr("must be a map of sections"));
}

TEST(SlamConfigTest, RejectsWrongTypesAndInvalidValues) {
  testing::TempDir dir;
  auto type = LoadSlamConfig(dir.Write("t.yaml", "log:\n  strict: maybe\n"), SlamConfig{});
  ASSERT_FALSE(type.ok());
  EXPECT_EQ(type.error().line, 2u);
  EXPECT_THAT(type.error().reason, HasSubstr("'log.strict' has a value of the wrong type: 'maybe'"));
  auto nested_type =
      LoadSlamConfig(dir.Write("n.yaml", "backend:\n  solver:\n    max_iterations: many\n"), SlamConfig{});
  ASSERT_FALSE(nested_type.ok());
  EXPECT_EQ(nested_type.error().line, 3u);
  EXPECT_THAT(nested_type.error().reason, HasSubstr("'backend.solver.max_iterations' has a value of the wrong type"));
  auto map_value = LoadSlamConfig(dir.Write("m.yaml", "grid:\n  resolution_m:\n    x: 1\n"), SlamConfig{});
  ASSERT_FALSE(map_value.ok());
  EXPECT_THAT(map_value.error().reason, HasSubstr("'grid.resolution_m' has a value of the wrong type"));
  auto value = LoadSlamConfig(dir.Write("v.yaml", "grid:\n  resolution_m: -0.05\n"), SlamConfig{});
  ASSERT_FALSE(value.ok());
  EXPECT_EQ(value.error().line, 2u);
  EXPECT_THAT(value.error().reason, HasSubstr("grid.resolution_m must be positive"));
  auto step = LoadSlamConfig(dir.Write("s.yaml", "refinement:\n  angular_step_rad: 0\n"), SlamConfig{});
  ASSERT_FALSE(step.ok());
  EXPECT_THAT(step.error().reason, HasSubstr("refinement.angular_step_rad must be positive"));
  auto syntax = LoadSlamConfig(dir.Write("y.yaml", "grid: [unclosed\n"), SlamConfig{});
  ASSERT_FALSE(syntax.ok());
  EXPECT_THAT(syntax.error().reason, HasSubstr("not valid YAML"));
}

TEST(SlamConfigTest, ReadsAndChecksTheLegFilter) {
  testing::TempDir dir;
  auto loaded = LoadSlamConfig(
      dir.Write("l.yaml",
                "legs:\n  enabled: true\n  model: \"my legs.yml\"\n  threshold: 0.7\n  drop_fragments: false\n"),
      SlamConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_TRUE(loaded.value().legs.enabled);
  EXPECT_EQ(loaded.value().legs.model, "my legs.yml");
  EXPECT_DOUBLE_EQ(loaded.value().legs.threshold, 0.7);
  EXPECT_FALSE(loaded.value().legs.drop_fragments);
  EXPECT_FALSE(SlamConfig{}.legs.enabled);
  // The model path survives printing and reading back, spaces and all.
  auto again = LoadSlamConfig(dir.Write("again.yaml", SlamConfigToYaml(loaded.value())), SlamConfig{});
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  EXPECT_EQ(again.value().legs.model, "my legs.yml");
  auto type = LoadSlamConfig(dir.Write("t.yaml", "legs:\n  threshold: high\n"), SlamConfig{});
  ASSERT_FALSE(type.ok());
  EXPECT_EQ(type.error().line, 2u);
  EXPECT_THAT(type.error().reason, HasSubstr("'legs.threshold' has a value of the wrong type: 'high'"));
  auto enabled = LoadSlamConfig(dir.Write("e.yaml", "legs:\n  enabled: sometimes\n"), SlamConfig{});
  ASSERT_FALSE(enabled.ok());
  EXPECT_THAT(enabled.error().reason, HasSubstr("'legs.enabled' has a value of the wrong type"));
  auto unknown = LoadSlamConfig(dir.Write("u.yaml", "legs:\n  treshold: 0.5\n"), SlamConfig{});
  ASSERT_FALSE(unknown.ok());
  EXPECT_THAT(unknown.error().reason, HasSubstr("unknown configuration key 'legs.treshold'"));
}

TEST(SlamConfigTest, AnUnknownRobustLossIsAnErrorNotAFallback) {
  testing::TempDir dir;
  auto loss = LoadSlamConfig(dir.Write("l.yaml", "backend:\n  solver:\n    robust_loss: tukey\n"), SlamConfig{});
  ASSERT_FALSE(loss.ok());
  EXPECT_EQ(loss.error().line, 3u);
  EXPECT_THAT(loss.error().reason, HasSubstr("'backend.solver.robust_loss'"));
  EXPECT_THAT(loss.error().reason, HasSubstr("'tukey'"));
  for (const char* name : {"none", "huber", "cauchy"}) {
    auto ok = LoadSlamConfig(dir.Write("ok.yaml", std::string("backend:\n  solver:\n    robust_loss: ") + name + "\n"),
                             SlamConfig{});
    ASSERT_TRUE(ok.ok()) << ok.error().ToString();
    EXPECT_STREQ(backend::RobustLossName(ok.value().backend.solver.robust_loss), name);
  }
}

struct BadValue {
  const char* yaml;
  const char* key;  // the full dotted key the error must name
};

// One out-of-range value per option family.
const BadValue kBadValues[] = {
    {"log:\n  laser:\n    max_range_m: 30\n    min_range_m: 50\n", "log.laser.max_range_m"},
    {"log:\n  laser:\n    max_range_m: -1\n", "log.laser.max_range_m"},
    {"log:\n  reorder_window_s: -1\n", "log.reorder_window_s"},
    {"grid:\n  resolution_m: 0\n", "grid.resolution_m"},
    {"grid:\n  log_odds_miss: 0.1\n", "grid.log_odds_miss"},
    {"insertion:\n  max_usable_range_m: 0\n", "insertion.max_usable_range_m"},
    {"map_image:\n  margin_cells: -1\n", "map_image.margin_cells"},
    {"map_image:\n  free_threshold: 0.9\n", "map_image.free_threshold"},
    {"rbpf:\n  particles: 0\n", "rbpf.particles"},
    {"fused_map:\n  fallback_misfit_ratio: 0\n", "fused_map.fallback_misfit_ratio"},
    {"fused_map:\n  fallback_misfit_margin_m: -0.01\n", "fused_map.fallback_misfit_margin_m"},
    {"fused_map:\n  consistency:\n    blocks: 9\n", "fused_map.consistency.blocks"},
    {"fused_map:\n  consistency:\n    max_misfit_m: 0\n", "fused_map.consistency.max_misfit_m"},
    {"rbpf:\n  resample_threshold: 1.5\n", "rbpf.resample_threshold"},
    {"rbpf:\n  motion:\n    srt: -0.1\n", "rbpf.motion.srt"},
    {"rbpf:\n  matcher:\n    kernel_size: 9\n", "rbpf.matcher.kernel_size"},
    {"rbpf:\n  matcher:\n    min_surface_spread: 0.6\n", "rbpf.matcher.min_surface_spread"},
    {"rbpf:\n  context:\n    same_landmark_probability: 1\n", "rbpf.context.same_landmark_probability"},
    {"rbpf:\n  matcher:\n    angular_odometry_reliability: -1\n", "rbpf.matcher.angular_odometry_reliability"},
    {"rbpf:\n  proposal:\n    linear_step_m: 0\n", "rbpf.proposal.linear_step_m"},
    {"rbpf:\n  context:\n    noise:\n      sigma_bearing_rad: 0\n", "rbpf.context.noise.sigma_bearing_rad"},
    {"rbpf:\n  context:\n    gate_mahalanobis_squared: 0\n", "rbpf.context.gate_mahalanobis_squared"},
    {"refinement:\n  refinements: -1\n", "refinement.refinements"},
    {"backend:\n  keyframes:\n    distance_m: 0\n", "backend.keyframes.distance_m"},
    {"backend:\n  relative:\n    sigma_xy_m: 0\n", "backend.relative.sigma_xy_m"},
    {"backend:\n  odometry:\n    sigma_yaw_per_m: -1\n", "backend.odometry.sigma_yaw_per_m"},
    {"backend:\n  degenerate_match_floor: 1.5\n", "backend.degenerate_match_floor"},
    {"backend:\n  odometry_scale_min: 3\n  odometry_scale_max: 2\n", "backend.odometry_scale_min"},
    {"backend:\n  submaps:\n    keyframes: 0\n", "backend.submaps.keyframes"},
    {"backend:\n  scan_closures:\n    keyframe_stride: 0\n", "backend.scan_closures.keyframe_stride"},
    {"backend:\n  scan_closures:\n    search:\n      min_known_fraction: 1.5\n",
     "backend.scan_closures.search.min_known_fraction"},
    {"backend:\n  scan_closures:\n    wide_candidates: 0\n", "backend.scan_closures.wide_candidates"},
    {"backend:\n  context:\n    drift_per_m: -1\n", "backend.context.drift_per_m"},
    {"backend:\n  detection_floor_m: -1\n", "backend.detection_floor_m"},
    {"backend:\n  online_resolve_every_keyframes: -1\n", "backend.online_resolve_every_keyframes"},
    {"backend:\n  solver:\n    max_iterations: -1\n", "backend.solver.max_iterations"},
    {"backend:\n  solver:\n    robust_loss: tukey\n", "backend.solver.robust_loss"},
    {"backend:\n  solver:\n    robust_scale: 0\n", "backend.solver.robust_scale"},
    {"backend:\n  outlier_chi2_pose: 0\n", "backend.outlier_chi2_pose"},
    {"fused_map:\n  rounds: -1\n", "fused_map.rounds"},
    {"fused_map:\n  refinement:\n    function_tolerance: 0\n", "fused_map.refinement.function_tolerance"},
    {"fused_map:\n  refinement:\n    recovery_below: 1.5\n", "fused_map.refinement.recovery_below"},
    {"fused_map:\n  refinement:\n    recovery_search:\n      window_rad: -1\n",
     "fused_map.refinement.recovery_search.window_rad"},
    {"legs:\n  threshold: 0\n", "legs.threshold"},
    {"legs:\n  threshold: 1.5\n", "legs.threshold"},
    {"legs:\n  threshold: -0.2\n", "legs.threshold"},
    {"legs:\n  enabled: true\ninsertion:\n  min_static_weight: 0\n", "legs.enabled"},
};

TEST(SlamConfigTest, EachBadValueIsRejectedByItsFullKey) {
  testing::TempDir dir;
  for (const BadValue& bad : kBadValues) {
    SCOPED_TRACE(bad.yaml);
    auto loaded = LoadSlamConfig(dir.Write("bad.yaml", bad.yaml), SlamConfig{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_THAT(loaded.error().reason, HasSubstr(bad.key));
    EXPECT_GT(loaded.error().line, 0u);  // the line of the key
  }
}

TEST(SlamConfigTest, ValidateNamesTheFullKey) {
  EXPECT_EQ(SlamConfig{}.Validate(), "");
  SlamConfig c;
  c.rbpf.matcher.kernel_size = 9;
  EXPECT_EQ(c.Validate(), "rbpf.matcher.kernel_size must be in 0..5");
  EXPECT_EQ(c.rbpf.matcher.Validate(), "kernel_size must be in 0..5");
  SlamConfig s;
  s.backend.scan_closures.search.window_m = -1;
  EXPECT_EQ(s.Validate(), "backend.scan_closures.search.window_m must not be negative");
}

TEST(SlamConfigTest, ReadsAndChecksTheOdometryEdges) {
  testing::TempDir dir;
  auto off = LoadSlamConfig(
      dir.Write("o.yaml", "backend:\n  odometry_edges: false\n  odometry:\n    sigma_xy_per_m: 0.1\n"), SlamConfig{});
  ASSERT_TRUE(off.ok()) << off.error().ToString();
  EXPECT_FALSE(off.value().backend.odometry_edges);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry.sigma_xy_per_m, 0.1);
  auto zero = LoadSlamConfig(dir.Write("z.yaml", "backend:\n  odometry:\n    sigma_yaw_rad: 0\n"), SlamConfig{});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().reason, HasSubstr("backend.odometry.sigma_yaw_rad must be positive"));
  auto floor = LoadSlamConfig(dir.Write("f.yaml", "backend:\n  degenerate_match_floor: 0.5\n"), SlamConfig{});
  ASSERT_TRUE(floor.ok()) << floor.error().ToString();
  EXPECT_DOUBLE_EQ(floor.value().backend.degenerate_match_floor, 0.5);
  auto above = LoadSlamConfig(dir.Write("a.yaml", "backend:\n  degenerate_match_floor: 1.5\n"), SlamConfig{});
  ASSERT_FALSE(above.ok());
  EXPECT_THAT(above.error().reason, HasSubstr("backend.degenerate_match_floor must lie in (0, 1]"));
}

TEST(SlamConfigTest, ReadsAndChecksTheFusedMapsSolverToleranceAndRecovery) {
  testing::TempDir dir;
  auto loose =
      LoadSlamConfig(dir.Write("l.yaml", "fused_map:\n  refinement:\n    function_tolerance: 0.01\n"), SlamConfig{});
  ASSERT_TRUE(loose.ok()) << loose.error().ToString();
  EXPECT_DOUBLE_EQ(loose.value().fused_map.refinement.function_tolerance, 0.01);
  auto zero =
      LoadSlamConfig(dir.Write("z.yaml", "fused_map:\n  refinement:\n    function_tolerance: 0\n"), SlamConfig{});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().reason, HasSubstr("fused_map.refinement.function_tolerance must be positive"));
  auto recovery = LoadSlamConfig(dir.Write("r.yaml",
                                           "fused_map:\n  refinement:\n    recovery_below: 0\n"
                                           "    recovery_search:\n      window_m: 0.3\n"),
                                 SlamConfig{});
  ASSERT_TRUE(recovery.ok()) << recovery.error().ToString();
  EXPECT_DOUBLE_EQ(recovery.value().fused_map.refinement.recovery_below, 0.0);
  EXPECT_DOUBLE_EQ(recovery.value().fused_map.refinement.recovery_search.window_m, 0.3);
  auto above_one =
      LoadSlamConfig(dir.Write("a.yaml", "fused_map:\n  refinement:\n    recovery_below: 1.5\n"), SlamConfig{});
  ASSERT_FALSE(above_one.ok());
  EXPECT_THAT(above_one.error().reason, HasSubstr("fused_map.refinement.recovery_below must lie in [0, 1]"));
}

TEST(SlamConfigTest, ReadsWhichScansMakeTheSubmaps) {
  testing::TempDir dir;
  auto keyframes =
      LoadSlamConfig(dir.Write("s.yaml", "backend:\n  submaps:\n    keyframe_scans_only: true\n"), SlamConfig{});
  ASSERT_TRUE(keyframes.ok()) << keyframes.error().ToString();
  EXPECT_TRUE(keyframes.value().backend.submaps.keyframe_scans_only);
  EXPECT_FALSE(SlamConfig{}.backend.submaps.keyframe_scans_only);
}

TEST(SlamConfigTest, ReadsAndChecksTheOdometryCalibration) {
  testing::TempDir dir;
  auto off = LoadSlamConfig(dir.Write("o.yaml",
                                      "backend:\n  calibrate_odometry: false\n  odometry_scale_min: 0.5\n"
                                      "  odometry_scale_max: 2\n"),
                            SlamConfig{});
  ASSERT_TRUE(off.ok()) << off.error().ToString();
  EXPECT_FALSE(off.value().backend.calibrate_odometry);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry_scale_min, 0.5);
  EXPECT_DOUBLE_EQ(off.value().backend.odometry_scale_max, 2.0);
  auto crossed =
      LoadSlamConfig(dir.Write("x.yaml", "backend:\n  odometry_scale_min: 3\n  odometry_scale_max: 2\n"), SlamConfig{});
  ASSERT_FALSE(crossed.ok());
  EXPECT_THAT(crossed.error().reason, HasSubstr("backend.odometry_scale_min must not be above odometry_scale_max"));
}

TEST(SlamConfigTest, ReadsAndChecksTheScanClosuresWidenedWindow) {
  testing::TempDir dir;
  auto wide = LoadSlamConfig(dir.Write("w.yaml",
                                       "backend:\n  scan_closures:\n    drift_m_per_m: 0.03\n    max_window_rad: 0.3\n"
                                       "    wide_cells: 8\n    wide_min_score: 0.9\n"
                                       "    drift_through_closures: false\n    widen_after_m: 15\n"),
                             SlamConfig{});
  ASSERT_TRUE(wide.ok()) << wide.error().ToString();
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.drift_m_per_m, 0.03);
  EXPECT_FALSE(wide.value().backend.scan_closures.drift_through_closures);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.widen_after_m, 15.0);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.max_window_rad, 0.3);
  EXPECT_EQ(wide.value().backend.scan_closures.wide_cells, 8);
  EXPECT_DOUBLE_EQ(wide.value().backend.scan_closures.wide_min_score, 0.9);
  auto negative =
      LoadSlamConfig(dir.Write("n.yaml", "backend:\n  scan_closures:\n    drift_rad_per_m: -0.1\n"), SlamConfig{});
  ASSERT_FALSE(negative.ok());
  EXPECT_THAT(negative.error().reason, HasSubstr("backend.scan_closures.drift_rad_per_m must not be negative"));
  auto negative_after =
      LoadSlamConfig(dir.Write("a.yaml", "backend:\n  scan_closures:\n    widen_after_m: -1\n"), SlamConfig{});
  ASSERT_FALSE(negative_after.ok());
  EXPECT_THAT(negative_after.error().reason, HasSubstr("backend.scan_closures.widen_after_m must not be negative"));
  auto no_cells =
      LoadSlamConfig(dir.Write("c.yaml", "backend:\n  scan_closures:\n    wide_candidates: 0\n"), SlamConfig{});
  ASSERT_FALSE(no_cells.ok());
  EXPECT_THAT(no_cells.error().reason, HasSubstr("backend.scan_closures.wide_candidates must be at least 1"));
}

// Every number of a configuration is finite: `.inf` or `.nan` would pass many range checks.
TEST(SlamConfigTest, RejectsNumbersThatAreNotFinite) {
  testing::TempDir dir;
  for (const std::string value : {".inf", "-.inf", ".nan"}) {
    auto loaded = LoadSlamConfig(dir.Write("c.yaml", "grid:\n  resolution_m: " + value + "\n"), SlamConfig{});
    ASSERT_FALSE(loaded.ok()) << value;
    EXPECT_EQ(loaded.error().line, 2u);
    EXPECT_THAT(loaded.error().reason, HasSubstr("grid.resolution_m must be a finite number"));
  }
  SlamConfig c;
  c.backend.context.drift_per_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(c.Validate(), "backend.context.drift_per_m must be a finite number");
}

// A key or a section given twice is an error, not "the first one wins".
TEST(SlamConfigTest, RejectsKeysAndSectionsSetTwice) {
  testing::TempDir dir;
  auto key = LoadSlamConfig(dir.Write("k.yaml", "rbpf:\n  particles: 10\n  particles: 20\n"), SlamConfig{});
  ASSERT_FALSE(key.ok());
  EXPECT_EQ(key.error().line, 3u);
  EXPECT_THAT(key.error().reason, HasSubstr("'rbpf.particles' is set twice"));
  auto section = LoadSlamConfig(
      dir.Write("s.yaml", "rbpf:\n  particles: 10\ngrid:\n  resolution_m: 0.1\nrbpf:\n  linear_update_m: 0.5\n"),
      SlamConfig{});
  ASSERT_FALSE(section.ok());
  EXPECT_EQ(section.error().line, 5u);
  auto complex_key = LoadSlamConfig(dir.Write("c.yaml", "? [a, b]\n: 1\n"), SlamConfig{});
  ASSERT_FALSE(complex_key.ok());
  EXPECT_THAT(complex_key.error().reason, HasSubstr("must be names"));
}

// The plausibility limits are settings too, and what they bound is checked against them.
TEST(SlamConfigTest, LimitsBoundParticlesAndTheMapPictureMargin) {
  testing::TempDir dir;
  auto particles = LoadSlamConfig(dir.Write("p.yaml", "rbpf:\n  particles: 100000000\n"), SlamConfig{});
  ASSERT_FALSE(particles.ok());
  EXPECT_THAT(particles.error().reason, HasSubstr("rbpf.particles must be at most limits.max_particles (10000)"));
  auto raised =
      LoadSlamConfig(dir.Write("r.yaml", "rbpf:\n  particles: 20000\nlimits:\n  max_particles: 20000\n"), SlamConfig{});
  EXPECT_TRUE(raised.ok());
  auto margin = LoadSlamConfig(dir.Write("m.yaml", "map_image:\n  margin_cells: 1000000000\n"), SlamConfig{});
  ASSERT_FALSE(margin.ok());
  EXPECT_THAT(margin.error().reason, HasSubstr("map_image.margin_cells must be in 0..10000"));
  auto zero = LoadSlamConfig(dir.Write("z.yaml", "limits:\n  max_threads: 0\n"), SlamConfig{});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().reason, HasSubstr("limits.max_threads must be at least 1"));
}

}  // namespace
}  // namespace contextslam::pipeline
