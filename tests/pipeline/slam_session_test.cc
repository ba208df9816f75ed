// The session on the bundled store-like sample (a simulated store with signs, people and
// TRUEPOS ground truth): fed frame by frame it gives what the offline stages give, and its
// snapshots follow the run.
#include "pipeline/slam_session.h"
#include "tests/testing/same_trajectory.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/fused_map.h"
#include "backend/fusion.h"
#include "backend/smooth_scan_refinement.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/odometry_repair.h"
#include "frontend/sensor_frames.h"
#include "mapping/grid_image.h"
#include "mapping/rbpf.h"
#include "pipeline/log_frames.h"

namespace contextslam::pipeline {
namespace {

using testing::ExpectSameTrajectory;

const std::string kSample = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/store-like.clf.gz";

std::vector<frontend::SensorFrame> SampleFrames() {
  frontend::CarmenReadReport report;
  auto frames = ReadLogFrames(kSample, frontend::CarmenReadOptions{}, &report);
  EXPECT_TRUE(frames) << frames.error().ToString();
  return frames ? frames.value() : std::vector<frontend::SensorFrame>{};
}

std::string Pgm(const mapping::OccupancyGrid& grid) {
  return mapping::FormatPgm(mapping::RenderGridImage(grid, mapping::GridImageOptions{}));
}

// The offline path written out stage by stage from the libraries below the pipeline: the repaired
// frames through the filter, its scans placed by the smooth alignment, the backend over them and
// the fused map.
struct Offline {
  mapping::MappingResult filter;
  backend::FusionResult fusion;
  mapping::MappingResult fused;
  frontend::Pose2 moved_by;  // the fused map's rigid move to the start
};

Offline RunOffline(std::vector<frontend::SensorFrame> frames, const SessionOptions& options) {
  const SlamConfig& config = options.config;
  frontend::MirrorUnsignedReversing(&frames);
  mapping::RbpfOptions rbpf = config.rbpf;
  rbpf.grid = config.grid;
  rbpf.insertion = config.insertion;
  rbpf.seed = options.seed;
  mapping::Rbpf filter(rbpf);
  for (const auto& frame : frames) filter.ProcessFrame(frame);
  Offline offline;
  offline.filter = filter.Result();
  backend::SmoothRefinementOptions smooth = config.fused_map.refinement;
  backend::RefineScansOnMap(frames, offline.filter.grid, config.rbpf.matcher, smooth, &offline.filter.trajectory);
  backend::FusionOptions fusion = config.backend;
  fusion.context_noise = config.rbpf.context.noise;
  auto fused = backend::FuseFilterResult(frames, offline.filter.trajectory, filter.matcher(), config.grid,
                                         config.insertion, fusion);
  EXPECT_TRUE(fused) << fused.error().ToString();
  offline.fusion = fused.value();
  backend::FusedMapReport report;
  offline.fused = backend::BuildFusedMap(frames, offline.fusion.trajectory, offline.fusion.keyframe_frames, config.grid,
                                         config.insertion, config.rbpf.matcher, config.fused_map,
                                         frames.front().odometry.pose, &report);
  offline.moved_by = report.moved_by;
  return offline;
}

TEST(SlamSessionTest, FedFrameByFrameWithSnapshotsItGivesTheOfflineResult) {
  const std::vector<frontend::SensorFrame> frames = SampleFrames();
  ASSERT_GT(frames.size(), 1000u);
  SessionOptions options;
  options.method = Method::kFused;
  SlamSession session(options);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    session.AddFrame(frames[i]);
    if (i % 20 == 0) session.Snapshot();  // snapshots must not change the run
  }
  auto product = session.Finish();
  ASSERT_TRUE(product) << product.error().ToString();
  const Offline offline = RunOffline(frames, options);

  ASSERT_TRUE(product.value().filter.has_value());
  ExpectSameTrajectory(product.value().filter->trajectory, offline.filter.trajectory);
  EXPECT_EQ(Pgm(product.value().filter->grid), Pgm(offline.filter.grid));
  ExpectSameTrajectory(product.value().map.trajectory, offline.fused.trajectory);
  EXPECT_EQ(Pgm(product.value().map.grid), Pgm(offline.fused.grid));
  ASSERT_EQ(product.value().map.landmarks.size(), offline.fusion.landmarks.size());
  ASSERT_TRUE(product.value().graph.has_value());
  // The graph is in the map's frame: the backend's graph moved as the fused map was.
  const backend::PoseGraph moved = backend::MovedGraph(offline.fusion.graph, offline.moved_by);
  ASSERT_EQ(product.value().graph->poses.size(), moved.poses.size());
  EXPECT_GT(std::hypot(offline.moved_by.x_m, offline.moved_by.y_m) + std::abs(offline.moved_by.theta_rad), 0.0);
  for (std::size_t k = 0; k < moved.poses.size(); ++k) {
    ASSERT_EQ(product.value().graph->poses[k].x_m, moved.poses[k].x_m) << "keyframe " << k;
    ASSERT_EQ(product.value().graph->poses[k].yaw_rad, moved.poses[k].yaw_rad) << "keyframe " << k;
  }
  EXPECT_FALSE(product.value().online_report.is_null());
}

TEST(SlamSessionTest, SnapshotsFollowTheRunAndTheFusedOneIsTheGraphs) {
  const std::vector<frontend::SensorFrame> frames = SampleFrames();
  SessionOptions options;
  options.method = Method::kFused;
  SlamSession session(options);
  EXPECT_EQ(session.Snapshot().frames, 0u);
  std::size_t corrected = 0;  // snapshots after the graph closed a loop and solved
  std::size_t free = 0, snapshots = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    session.AddFrame(frames[i]);
    if (i % 50 != 49) continue;
    const SessionSnapshot s = session.Snapshot();
    ASSERT_EQ(s.frames, i + 1);
    ASSERT_EQ(s.timestamp_s, frames[i].timestamp_s);
    ASSERT_TRUE(s.fused);
    EXPECT_EQ(s.pose.x_m, session.CurrentPose().x_m);
    ASSERT_FALSE(s.trajectory.empty());
    EXPECT_EQ(s.trajectory.back().pose.x_m, s.pose.x_m) << "the last frame ends the trajectory";
    // The grid holds the keyframes' scans at their graph poses: the robot stands in free space.
    free += s.grid.LogOdds(s.grid.WorldToCell(s.pose.Translation())) < 0.0f ? 1 : 0;
    ++snapshots;
    if (s.loop_closures > 0 && s.graph_solves > 0) ++corrected;
  }
  EXPECT_GT(corrected, 0u) << "the sample's signs and aisles close loops online";
  EXPECT_GE(free, snapshots * 9 / 10) << "pose and grid of a snapshot are in one frame";
  const SessionSnapshot last = session.Snapshot();
  EXPECT_FALSE(last.landmarks.empty()) << "the sample's signs are landmarks of the online graph";
}

TEST(SlamSessionTest, EveryMethodsSnapshotIsItsOwnEstimate) {
  const std::vector<frontend::SensorFrame> frames = SampleFrames();
  const std::size_t half = frames.size() / 2;
  for (const Method method : {Method::kOdometry, Method::kRbpf, Method::kContextSlam}) {
    SessionOptions options;
    options.method = method;
    SlamSession session(options);
    for (std::size_t i = 0; i < half; ++i) session.AddFrame(frames[i]);
    const SessionSnapshot s = session.Snapshot();
    EXPECT_FALSE(s.fused);
    EXPECT_EQ(s.frames, half);
    if (method == Method::kOdometry) {
      EXPECT_EQ(s.pose.x_m, frames[half - 1].odometry.pose.x_m);
      EXPECT_EQ(s.trajectory.size(), half);
    }
    EXPECT_EQ(s.landmarks.empty(), method != Method::kContextSlam) << MethodName(method);
  }
}

TEST(SlamSessionTest, WithoutTheOnlineGraphAFusedSnapshotIsTheFiltersAndFinishTheSame) {
  const std::vector<frontend::SensorFrame> frames = SampleFrames();
  SessionOptions options;
  options.method = Method::kFused;
  options.online_graph = false;
  SlamSession session(options);
  for (std::size_t i = 0; i < frames.size() / 2; ++i) session.AddFrame(frames[i]);
  const SessionSnapshot s = session.Snapshot();
  EXPECT_FALSE(s.fused);
  EXPECT_FALSE(s.landmarks.empty()) << "the filter's text landmarks";
  auto product = session.Finish();
  ASSERT_TRUE(product) << product.error().ToString();
  EXPECT_TRUE(product.value().graph.has_value()) << "Finish() still runs the backend";
  EXPECT_TRUE(product.value().online_report.is_null());
}

// A robot's long-running session keeps no frames: the run is the same, and Finish() gives the
// filter's map and trajectory (its update poses) as they stand, without placing the scans again.
TEST(SlamSessionTest, WithoutKeptFramesTheRunIsTheSameAndFinishGivesTheFiltersEstimate) {
  std::vector<frontend::SensorFrame> frames = SampleFrames();
  SessionOptions options;
  options.method = Method::kContextSlam;
  SlamSession keeping(options);
  options.keep_frames = false;
  SlamSession forgetting(options);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    keeping.AddFrame(frames[i]);
    forgetting.AddFrame(frames[i]);
    if (i % 200 != 199) continue;
    const SessionSnapshot kept = keeping.Snapshot();
    const SessionSnapshot forgot = forgetting.Snapshot();
    ASSERT_EQ(forgot.frames, i + 1);
    ExpectSameTrajectory(forgot.trajectory, kept.trajectory);
    EXPECT_EQ(Pgm(forgot.grid), Pgm(kept.grid));
  }
  EXPECT_EQ(forgetting.filter_updates(), keeping.filter_updates());
  EXPECT_GT(forgetting.filter_updates(), 50u);
  auto kept = keeping.Finish();
  auto forgot = forgetting.Finish();
  ASSERT_TRUE(kept) << kept.error().ToString();
  ASSERT_TRUE(forgot) << forgot.error().ToString();
  EXPECT_EQ(forgot.value().frames, frames.size());
  EXPECT_EQ(forgot.value().log_duration_s, kept.value().log_duration_s);
  EXPECT_EQ(forgot.value().map.landmarks.size(), kept.value().map.landmarks.size());
  EXPECT_EQ(forgot.value().filter_report["refined_scans"], 0);

  frontend::MirrorUnsignedReversing(&frames);
  mapping::RbpfOptions rbpf = options.config.rbpf;
  rbpf.grid = options.config.grid;
  rbpf.insertion = options.config.insertion;
  mapping::Rbpf filter(rbpf);
  for (const auto& frame : frames) filter.ProcessFrame(frame);
  const mapping::MappingResult unplaced = filter.Result();
  // A pose per filter update, then the last frame's: the session kept nothing per frame.
  std::vector<frontend::StampedPose> expected = filter.UpdateTrajectory();
  ASSERT_FALSE(filter.UpdateFrames().back()) << "the sample's last frame is not an update";
  expected.push_back({frames.back().timestamp_s, filter.CurrentPose()});
  ExpectSameTrajectory(forgot.value().map.trajectory, expected);
  EXPECT_EQ(forgot.value().map.trajectory.size(), forgetting.filter_updates() + 2);
  EXPECT_EQ(Pgm(forgot.value().map.grid), Pgm(unplaced.grid));
}

// A fused session of hours keeps no frames either: its online graph keeps the scans of the views
// it has not seen (tests/backend/online_fusion_test.cc), and Finish() gives the graph's map,
// keyframes and landmarks as they stand. The sample's robot never comes back to a view it had
// (within backend.online_revisit_radius_m and _heading_rad), and its graph is shorter than the
// solve window, so here the session without frames is the one with them, bit for bit, given the
// same association (the lifelong graph drops readings near a landmark of their text).
TEST(SlamSessionTest, ALifelongFusedSessionFinishesWithItsOnlineGraph) {
  const std::vector<frontend::SensorFrame> frames = SampleFrames();
  SessionOptions options;
  options.method = Method::kFused;
  options.config.backend.context.new_landmark_min_separation_m =
      options.config.backend.online_lifelong_same_text_separation_m;
  SlamSession keeping(options);
  options.keep_frames = false;
  SlamSession lifelong(options);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    keeping.AddFrame(frames[i]);
    lifelong.AddFrame(frames[i]);
    if (i % 300 != 299) continue;
    const SessionSnapshot kept = keeping.Snapshot();
    const SessionSnapshot forgot = lifelong.Snapshot();
    ASSERT_TRUE(forgot.fused);
    ASSERT_EQ(forgot.keyframe_views, kept.keyframe_views) << "no view seen twice";
    ExpectSameTrajectory(forgot.trajectory, kept.trajectory);
    EXPECT_EQ(Pgm(forgot.grid), Pgm(kept.grid));
  }
  const SessionSnapshot last = lifelong.Snapshot();
  ASSERT_LT(last.trajectory.size(), static_cast<std::size_t>(options.config.backend.online_lifelong_window_keyframes));
  EXPECT_GT(last.loop_closures, 0u);
  auto product = lifelong.Finish();
  ASSERT_TRUE(product) << product.error().ToString();
  ASSERT_TRUE(product.value().graph.has_value());
  ASSERT_TRUE(product.value().filter.has_value());
  EXPECT_FALSE(product.value().online_report.is_null());
  EXPECT_EQ(product.value().frames, frames.size());
  // Finish() solved the whole graph once more: the product is the snapshot after it.
  const SessionSnapshot finished = lifelong.Snapshot();
  EXPECT_EQ(finished.graph_solves, last.graph_solves + 1);
  ExpectSameTrajectory(product.value().map.trajectory, finished.trajectory);
  EXPECT_EQ(Pgm(product.value().map.grid), Pgm(finished.grid));
  EXPECT_EQ(product.value().map.landmarks.size(), last.landmarks.size());
  EXPECT_FALSE(last.landmarks.empty());
}

TEST(SlamSessionTest, SessionsShareAFilterRunWhenOnlyTheirFinishDiffers) {
  SessionOptions fused;
  fused.online_graph = false;
  SessionOptions contextslam = fused;
  contextslam.method = Method::kContextSlam;
  SessionOptions laser_closures_only = fused;
  laser_closures_only.config.backend.context_closures = false;
  laser_closures_only.config.refinement.enabled = false;
  EXPECT_TRUE(SharesFilterRun(fused, contextslam));
  EXPECT_TRUE(SharesFilterRun(fused, laser_closures_only));
  SessionOptions rbpf = fused;
  rbpf.method = Method::kRbpf;  // no context in the filter
  EXPECT_FALSE(SharesFilterRun(fused, rbpf));
  SessionOptions other_seed = fused;
  other_seed.seed = 1;
  EXPECT_FALSE(SharesFilterRun(fused, other_seed));
  SessionOptions fewer_particles = fused;
  fewer_particles.config.rbpf.particles = 10;
  EXPECT_FALSE(SharesFilterRun(fused, fewer_particles));
  SessionOptions other_grid = fused;
  other_grid.config.grid.resolution_m = 0.1;
  EXPECT_FALSE(SharesFilterRun(fused, other_grid));
  SessionOptions online = fused;
  online.online_graph = true;  // the online graph is part of the run
  EXPECT_FALSE(SharesFilterRun(online, contextslam));
  EXPECT_TRUE(SharesFilterRun(online, online));
  SessionOptions odometry = fused;
  odometry.method = Method::kOdometry;
  EXPECT_FALSE(SharesFilterRun(odometry, rbpf));
}

TEST(SlamSessionTest, FinishedAsAnotherVariantItGivesThatVariantsOwnSession) {
  std::vector<frontend::SensorFrame> frames = SampleFrames();
  frames.resize(frames.size() / 2);  // the first aisles and their signs: enough for the backend
  SessionOptions fused;
  fused.online_graph = false;
  SessionOptions laser = fused;
  laser.config.backend.context_closures = false;
  SessionOptions contextslam = fused;
  contextslam.method = Method::kContextSlam;
  SlamSession shared(fused);
  SlamSession own(laser);
  for (const auto& frame : frames) {
    shared.AddFrame(frame);
    own.AddFrame(frame);
  }
  auto as_laser = shared.Finish(laser);
  auto expected = own.Finish();
  ASSERT_TRUE(as_laser && expected);
  ExpectSameTrajectory(as_laser.value().map.trajectory, expected.value().map.trajectory);
  EXPECT_EQ(Pgm(as_laser.value().map.grid), Pgm(expected.value().map.grid));
  EXPECT_EQ(as_laser.value().backend_report["context_loop_closures"], 0);

  SlamSession shared_again(fused);
  for (const auto& frame : frames) shared_again.AddFrame(frame);
  auto as_contextslam = shared_again.Finish(contextslam);
  ASSERT_TRUE(as_contextslam);
  EXPECT_FALSE(as_contextslam.value().graph.has_value()) << "contextslam has no backend";
  // contextslam's map is the fused variant's filter map.
  ExpectSameTrajectory(as_contextslam.value().map.trajectory, expected.value().filter->trajectory);
}

TEST(SlamSessionTest, AFusedMapThatAgreesLessThanTheFiltersGivesWayToIt) {
  std::vector<frontend::SensorFrame> frames = SampleFrames();
  frames.resize(frames.size() / 2);
  SessionOptions fused;
  fused.online_graph = false;
  // A run whose fused map contradicts itself a little more than the filter's does: with every
  // sign mapped again at each pose error past the gate.
  fused.config.rbpf.context.min_same_text_separation_m = 0.0;
  // Any misfit above the filter's counts as worse: the fallback is forced.
  SessionOptions strict = fused;
  strict.config.fused_map.fallback_misfit_ratio = 1e-9;
  strict.config.fused_map.fallback_misfit_margin_m = 0.0;
  SlamSession session(fused);
  for (const auto& frame : frames) session.AddFrame(frame);
  auto product = session.Finish(strict);
  ASSERT_TRUE(product) << product.error().ToString();
  const SessionProduct& p = product.value();
  const nlohmann::json& consistency = p.backend_report["consistency"];
  EXPECT_GT(consistency["fused_comparisons"].get<double>(), 1e5);
  EXPECT_GT(consistency["fused_misfit_m"].get<double>(), 0.0);
  EXPECT_EQ(p.backend_report["published"], "filter");
  ASSERT_TRUE(p.filter.has_value());
  ExpectSameTrajectory(p.map.trajectory, p.filter->trajectory);
  EXPECT_EQ(Pgm(p.map.grid), Pgm(p.filter->grid));
  EXPECT_TRUE(p.graph.has_value()) << "the graph is still written, beside the report's verdict";
}

TEST(SlamSessionTest, FinishWithoutFramesIsAnError) {
  SlamSession session(SessionOptions{});
  auto product = session.Finish();
  ASSERT_FALSE(product);
  EXPECT_NE(product.error().ToString().find("no laser scan"), std::string::npos);
}

}  // namespace
}  // namespace contextslam::pipeline
