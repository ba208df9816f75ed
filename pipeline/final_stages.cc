#include "pipeline/final_stages.h"

#include <chrono>

#include <Eigen/Geometry>

#include "backend/fused_map.h"
#include "backend/fusion.h"
#include "backend/map_consistency.h"
#include "backend/smooth_scan_refinement.h"
#include "mapping/scan_refinement.h"
#include "pipeline/session_report.h"

namespace contextslam::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The landmarks moved rigidly by 'by' (a position p becomes by ⊕ p), covariances turned with them.
std::vector<mapping::ContextLandmark> MovedLandmarks(std::vector<mapping::ContextLandmark> landmarks,
                                                     const frontend::Pose2& by) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(by.theta_rad).toRotationMatrix();
  for (mapping::ContextLandmark& landmark : landmarks) {
    landmark.mean_m = by.TransformPoint(landmark.mean_m);
    landmark.covariance = r * landmark.covariance * r.transpose();
  }
  return landmarks;
}

// Measures how much the filter's and the fused map contradict themselves (report "consistency")
// and, when the fused one does more (fused_map.fall_back_to_filter), puts the filter's map in
// its place. Returns whether it did.
bool FallBackWhenLessConsistent(const std::vector<frontend::SensorFrame>& frames, const MapProduct& filtered,
                                const SlamConfig& config, FusedStageResult* stage) {
  const backend::FusedMapOptions& options = config.fused_map;
  const backend::MapConsistency filter =
      backend::MeasureMapConsistency(frames, filtered.trajectory, config.insertion, options.consistency);
  const backend::MapConsistency fused =
      backend::MeasureMapConsistency(frames, stage->map.trajectory, config.insertion, options.consistency);
  const bool fall_back = options.fall_back_to_filter && backend::FusedMapIsLessConsistent(filter, fused, options);
  stage->report["consistency"] = {{"filter_misfit_m", filter.mean_misfit_m},
                                  {"fused_misfit_m", fused.mean_misfit_m},
                                  {"filter_comparisons", filter.comparisons},
                                  {"fused_comparisons", fused.comparisons}};
  if (fall_back) stage->map = filtered;
  return fall_back;
}

// The filter's stage from its map and trajectory, as placed or not.
FilterStageResult FilterStage(mapping::MappingResult result, const mapping::Rbpf& filter,
                              const SessionOptions& options) {
  FilterStageResult stage;
  stage.report = FilterReportJson(filter.updates(), options.config.rbpf.particles);
  stage.report["tracking_time_s"] = filter.tracking_seconds();
  stage.map.grid = std::move(result.grid);
  stage.map.trajectory = std::move(result.trajectory);
  stage.map.has_context = UsesContext(options.method);
  if (stage.map.has_context) stage.map.landmarks = filter.BestParticle().context->landmarks();
  return stage;
}

}  // namespace

backend::FusionOptions BackendOptions(const SessionOptions& options) {
  backend::FusionOptions fusion = options.config.backend;
  fusion.context_noise = options.config.rbpf.context.noise;
  fusion.threads = options.threads;
  return fusion;
}

FilterStageResult PlaceFilterScans(const std::vector<frontend::SensorFrame>& frames, const mapping::Rbpf& filter,
                                   const SessionOptions& options) {
  const SlamConfig& config = options.config;
  mapping::MappingResult result = filter.Result();
  const auto start = Clock::now();
  std::size_t refined = 0;
  if (config.smooth_refinement && config.refinement.enabled) {
    backend::SmoothRefinementOptions smooth = config.fused_map.refinement;
    smooth.enabled = true;  // fused_map.refinement.enabled is the fused map's switch, not the filter's
    smooth.threads = options.threads;
    // The filter's matcher options: they drop the beams its insertion drops.
    refined = backend::RefineScansOnMap(frames, result.grid, filter.matcher().options(), smooth, &result.trajectory);
  } else {
    mapping::ScanRefinementOptions refinement = config.refinement;
    refinement.threads = options.threads;
    refined = mapping::RefineScansOnFinalMap(frames, filter.matcher(), refinement, &result);
  }
  FilterStageResult stage = FilterStage(std::move(result), filter, options);
  stage.report["refinement_time_s"] = SecondsSince(start);
  stage.report["refined_scans"] = refined;
  return stage;
}

FilterStageResult UnplacedFilterResult(const mapping::Rbpf& filter, const SessionOptions& options) {
  FilterStageResult stage = FilterStage(filter.Result(), filter, options);
  stage.report["refined_scans"] = 0;
  return stage;
}

frontend::Result<FusedStageResult> FuseAndRender(const std::vector<frontend::SensorFrame>& frames,
                                                 const MapProduct& filtered, const mapping::ScanMatcher& matcher,
                                                 const SessionOptions& options) {
  const SlamConfig& config = options.config;
  const auto start = Clock::now();
  auto fused = backend::FuseFilterResult(frames, filtered.trajectory, matcher, config.grid, config.insertion,
                                         BackendOptions(options));
  if (!fused) return fused.error();
  backend::FusedMapOptions fused_map_options = config.fused_map;
  fused_map_options.refinement.threads = options.threads;
  backend::FusedMapReport fused_map_report;
  const auto fused_map_start = Clock::now();
  // The filter's map frame is where its first frame's odometry put the robot.
  mapping::MappingResult map = backend::BuildFusedMap(
      frames, fused.value().trajectory, fused.value().keyframe_frames, config.grid, config.insertion,
      config.rbpf.matcher, fused_map_options, frames.front().odometry.pose, &fused_map_report);
  FusedStageResult stage;
  stage.map = {std::move(map.grid), std::move(map.trajectory),
               MovedLandmarks(fused.value().landmarks, fused_map_report.moved_by), true};
  stage.graph = backend::MovedGraph(fused.value().graph, fused_map_report.moved_by);
  stage.report = BackendReportJson(fused.value(), SecondsSince(start));
  stage.report["aligned_scans"] = fused_map_report.aligned_scans;
  stage.report["anchored_to_start"] = fused_map_report.anchored;
  stage.report["moved_by"] = {{"x_m", fused_map_report.moved_by.x_m},
                              {"y_m", fused_map_report.moved_by.y_m},
                              {"theta_rad", fused_map_report.moved_by.theta_rad}};
  stage.report["graph_frame"] = "map";  // graph.g2o is moved with the map
  stage.report["seconds"]["fused_map"] = SecondsSince(fused_map_start);
  const auto consistency_start = Clock::now();
  const bool fell_back = FallBackWhenLessConsistent(frames, filtered, config, &stage);
  stage.report["seconds"]["consistency"] = SecondsSince(consistency_start);
  stage.report["published"] = fell_back ? "filter" : "fused";
  return stage;
}

}  // namespace contextslam::pipeline
