#include "pipeline/slam_session.h"

#include <malloc.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <limits>
#include <utility>

#include "backend/online_fusion.h"
#include "frontend/legs/default_model.h"
#include "frontend/legs/leg_detector.h"
#include "frontend/odometry_repair.h"
#include "mapping/dead_reckoning_mapper.h"
#include "mapping/rbpf.h"
#include "mapping/scan_inserter.h"
#include "pipeline/final_stages.h"
#include "pipeline/session_report.h"

namespace contextslam::pipeline {
namespace {

mapping::RbpfOptions FilterOptions(const SessionOptions& options) {
  mapping::RbpfOptions rbpf = options.config.rbpf;
  rbpf.use_context = UsesContext(options.method);
  rbpf.grid = options.config.grid;
  rbpf.insertion = options.config.insertion;
  rbpf.seed = options.seed;
  rbpf.threads = options.threads;
  rbpf.frame_poses = options.keep_frames;  // a session of hours keeps nothing per frame
  return rbpf;
}

// The configuration a session reads while frames arrive: what only Finish() reads set to its
// defaults, as YAML.
std::string RunConfigYaml(SlamConfig config) {
  const SlamConfig defaults;
  config.map_image = defaults.map_image;
  config.refinement = defaults.refinement;
  config.smooth_refinement = defaults.smooth_refinement;
  config.backend = defaults.backend;
  config.fused_map = defaults.fused_map;
  return SlamConfigToYaml(config);
}

bool RunsOnlineGraph(const SessionOptions& options) { return options.method == Method::kFused && options.online_graph; }

}  // namespace

bool SharesFilterRun(const SessionOptions& a, const SessionOptions& b) {
  if (RunsFilter(a.method) != RunsFilter(b.method) || UsesContext(a.method) != UsesContext(b.method)) return false;
  if (RunsOnlineGraph(a) || RunsOnlineGraph(b)) {
    return a.method == b.method && RunsOnlineGraph(a) == RunsOnlineGraph(b) && a.seed == b.seed &&
           a.threads == b.threads && SlamConfigToYaml(a.config) == SlamConfigToYaml(b.config);
  }
  return a.seed == b.seed && a.threads == b.threads && RunConfigYaml(a.config) == RunConfigYaml(b.config);
}

struct SlamSession::State {
  std::vector<frontend::SensorFrame> frames;  // every frame, or without keep_frames the last one
  std::size_t frames_fed = 0;
  double first_timestamp_s = 0.0;
  frontend::UnsignedReversingMirror mirror;
  std::optional<mapping::DeadReckoningMapper> dead_reckoning;  // kOdometry
  std::unique_ptr<mapping::Rbpf> filter;                       // every other method
  std::unique_ptr<backend::OnlineFusion> online;               // kFused
  std::size_t filter_updates = 0;                              // filter->updates().size() after the last frame
  std::optional<frontend::InputError> online_error;            // the first failed online solve
  // The fused snapshot's grid: the keyframes' scans at their graph poses, redrawn after a solve.
  std::optional<mapping::OccupancyGrid> fused_grid;
  std::size_t fused_grid_revision = 0;
  std::size_t fused_grid_keyframes = 0;
  // legs.enabled: gives every scan its static weights before anything reads it.
  std::optional<frontend::legs::LegDetector> legs;
  std::optional<frontend::InputError> legs_error;  // the leg model could not be read
  bool finished = false;
};

SlamSession::SlamSession(const SessionOptions& options) : options_(options), state_(std::make_unique<State>()) {
  if (options_.config.legs.enabled) {
    auto model = frontend::legs::LoadLegModel(options_.config.legs.model);
    if (model) {
      frontend::legs::LegDetectorOptions detector;
      detector.threshold = options_.config.legs.threshold;
      detector.drop_fragments = options_.config.legs.drop_fragments;
      state_->legs.emplace(*model.value(), detector);
    } else {
      state_->legs_error = model.error();
    }
  }
  if (RunsFilter(options_.method)) {
    state_->filter = std::make_unique<mapping::Rbpf>(FilterOptions(options_));
    if (options_.method == Method::kFused && options_.online_graph) {
      // A session of hours keeps only the views it has not seen (OnlineFusion, lifelong).
      state_->online = std::make_unique<backend::OnlineFusion>(BackendOptions(options_), state_->filter->matcher(),
                                                               options_.config.grid, options_.config.insertion,
                                                               !options_.keep_frames);
    }
  } else {
    state_->dead_reckoning.emplace(options_.config.grid, options_.config.insertion);
  }
}

SlamSession::~SlamSession() = default;

std::size_t SlamSession::frames() const { return state_->frames_fed; }

std::size_t SlamSession::filter_updates() const { return state_->filter_updates; }

std::size_t SlamSession::filter_history_tree_depth() const {
  return state_->filter ? state_->filter->HistoryTreeDepth() : 0;
}

void SlamSession::AddFrame(const frontend::SensorFrame& frame) { AddFrame(frontend::SensorFrame(frame)); }

void SlamSession::AddFrame(frontend::SensorFrame&& frame) {
  State& s = *state_;
  assert(!s.finished && "no frames after Finish()");
  if (s.frames_fed == 0) s.first_timestamp_s = frame.timestamp_s;
  ++s.frames_fed;
  if (!options_.keep_frames) s.frames.clear();
  s.frames.push_back(std::move(frame));
  if (s.legs) {
    frontend::LaserScan& scan = s.frames.back().scan;
    scan.static_weights = frontend::legs::StaticWeights(scan, s.legs->Detect(scan), s.legs->options().threshold,
                                                        options_.config.insertion.min_static_weight);
  }
  if (options_.config.mirror_unsigned_reversing) s.mirror.Apply(&s.frames.back());
  const frontend::SensorFrame& repaired = s.frames.back();
  if (s.dead_reckoning) {
    s.dead_reckoning->AddFrame(repaired);
    return;
  }
  s.filter->ProcessFrame(repaired);
  const bool updated = s.frames_fed == 1 || s.filter->updates().size() > s.filter_updates;
  s.filter_updates = s.filter->updates().size();
  if (!s.online || s.online_error) return;
  std::vector<frontend::Pose2> update_poses;
  if (updated) {
    for (const frontend::StampedPose& p : s.filter->UpdateTrajectory()) update_poses.push_back(p.pose);
  }
  auto added = s.online->AddFrame(repaired, s.filter->CurrentPose(), updated ? &update_poses : nullptr);
  if (!added) s.online_error = added.error();
}

frontend::Pose2 SlamSession::CurrentPose() const {
  const State& s = *state_;
  if (s.frames.empty()) return {};
  if (s.dead_reckoning) return s.dead_reckoning->result().trajectory.back().pose;
  return s.online ? s.online->CorrectedPose() : s.filter->CurrentPose();
}

SessionSnapshot SlamSession::Snapshot() {
  State& s = *state_;
  SessionSnapshot snapshot;
  snapshot.frames = s.frames_fed;
  snapshot.grid = mapping::OccupancyGrid(options_.config.grid);
  if (s.frames.empty()) return snapshot;
  snapshot.timestamp_s = s.frames.back().timestamp_s;
  if (s.dead_reckoning) {
    const mapping::MappingResult& result = s.dead_reckoning->result();
    snapshot.grid = result.grid;
    snapshot.pose = CurrentPose();
    snapshot.trajectory = result.trajectory;
    return snapshot;
  }
  if (!s.online) {
    const mapping::Particle& best = s.filter->BestParticle();
    snapshot.grid = best.grid;
    snapshot.pose = CurrentPose();
    if (UsesContext(options_.method)) snapshot.landmarks = best.context->landmarks();
    snapshot.trajectory = s.filter->UpdateTrajectory();
  } else {
    const backend::OnlineFusion& online = *s.online;
    snapshot.fused = true;
    snapshot.pose = CurrentPose();
    snapshot.landmarks = online.Landmarks();
    snapshot.trajectory = online.KeyframeTrajectory();
    snapshot.graph_solves = online.solves();
    snapshot.loop_closures = online.loop_closures();
    snapshot.keyframe_views = online.keyframe_frames().size() - online.thinned_keyframes();
    snapshot.submaps = online.submaps();
    snapshot.cross_check = online.cross_check();
    if (!s.fused_grid || s.fused_grid_revision != online.revision()) {
      s.fused_grid.emplace(options_.config.grid);
      s.fused_grid_revision = online.revision();
      s.fused_grid_keyframes = 0;
    }
    for (; s.fused_grid_keyframes < snapshot.trajectory.size(); ++s.fused_grid_keyframes) {
      const frontend::LaserScan* scan = online.KeyframeScan(s.fused_grid_keyframes);
      if (scan == nullptr) continue;  // a revisit of a view drawn already
      mapping::InsertScan(snapshot.trajectory[s.fused_grid_keyframes].pose, *scan, options_.config.insertion,
                          &*s.fused_grid);
    }
    snapshot.grid = *s.fused_grid;
  }
  if (snapshot.trajectory.empty() || snapshot.trajectory.back().timestamp_s != snapshot.timestamp_s) {
    snapshot.trajectory.push_back({snapshot.timestamp_s, snapshot.pose});
  }
  return snapshot;
}

frontend::Result<SessionProduct> SlamSession::Finish() { return Finish(options_); }

frontend::Result<SessionProduct> SlamSession::Finish(const SessionOptions& options) {
  assert(SharesFilterRun(options_, options) && "Finish(options) of another run");
  State& s = *state_;
  assert(!s.finished && "Finish() once");
  s.finished = true;
  if (s.legs_error) return *s.legs_error;
  if (s.frames.empty()) return frontend::InputError{"session", 0, "no laser scan to map"};
  if (s.online_error) return *s.online_error;
  if (!options_.keep_frames && options.method == Method::kFused && !s.online) {
    return frontend::InputError{"session", 0, "the backend needs every frame, and the session kept none"};
  }
  // Without the frames, a fused session's product is its online graph as it stands.
  std::optional<SessionSnapshot> online_state;
  if (!options_.keep_frames && options.method == Method::kFused) {
    // Its re-solves held all but the latest keyframes: the last one moves them all.
    if (auto solved = s.online->SolveWhole(); !solved) return solved.error();
    online_state = Snapshot();
  }
  SessionProduct product;
  product.frames = s.frames_fed;
  product.log_duration_s = s.frames.back().timestamp_s - s.first_timestamp_s;
  product.odometry_steps_mirrored = s.mirror.mirrored();
  if (s.dead_reckoning) {
    const mapping::MappingResult& result = s.dead_reckoning->result();
    product.map = {result.grid, result.trajectory, {}, false};
    return product;
  }
  // No frame follows: the other particles' maps only take memory. Their tiles are small blocks
  // the allocator would otherwise keep for itself; hand them back before the final stages and
  // the pictures take their own.
  s.filter->KeepOnlyBestParticle();
  malloc_trim(0);
  const FilterStageResult filtered =
      options_.keep_frames ? PlaceFilterScans(s.frames, *s.filter, options) : UnplacedFilterResult(*s.filter, options);
  product.map = filtered.map;
  product.filter_report = filtered.report;
  if (options.method != Method::kFused) return product;
  if (s.online) product.online_report = OnlineReportJson(*s.online);
  if (online_state) {
    product.filter = std::move(product.map);
    product.map = {std::move(online_state->grid), std::move(online_state->trajectory),
                   std::move(online_state->landmarks), UsesContext(options.method)};
    product.graph = s.online->graph();
    return product;
  }
  auto fused = FuseAndRender(s.frames, filtered.map, s.filter->matcher(), options);
  if (!fused) return fused.error();
  product.filter = std::move(product.map);
  product.map = std::move(fused.value().map);
  product.graph = std::move(fused.value().graph);
  product.backend_report = std::move(fused.value().report);
  return product;
}

}  // namespace contextslam::pipeline
