#pragma once

// The SLAM pipeline as one object: frames go in one at a time (from a log, a bag or a robot),
// Snapshot() gives the best estimate of the run so far, Finish() the final product that `map`
// writes. Every command that maps (map, bench, study, search) goes through it.
//
//   AddFrame ─► odometry repair ─► method: dead reckoning | particle filter ─► (fused) online graph
//   Finish   ─► final placement of the filter's scans ─► (fused) full backend solve ─► fused map
//
// Deterministic: the same frames, options, seed and thread count give the same snapshots and
// the same product, bit for bit. The online graph runs in the caller's thread inside AddFrame
// (its re-solves take milliseconds), so nothing depends on how fast the caller calls.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/cross_check.h"
#include "backend/pose_graph.h"
#include "frontend/input_error.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/context_ekf.h"
#include "mapping/occupancy_grid.h"
#include "pipeline/method.h"
#include "pipeline/slam_config.h"

namespace contextslam::pipeline {

struct SessionOptions {
  Method method = Method::kFused;
  int threads = 1;
  std::uint64_t seed = 0;
  SlamConfig config;
  // kFused: run the pose graph while frames arrive, for Snapshot(). Off, a fused session's
  // snapshots are the filter's, and the graph runs only in Finish() (what offline `map` needs:
  // on Intel the online graph adds two thirds to the run's time and 60 % to its memory).
  bool online_graph = true;
  // Keep every frame for Finish(): its final placement of the scans and the backend read them
  // all (what `map` needs). Off, for a robot that maps for hours, the session keeps no frame
  // once the filter has read it, so its memory grows with the area mapped and not with the time
  // (a frame is a few kB); Finish() then gives the filter's map and trajectory as they stand,
  // the trajectory a pose per filter update and the last frame's. With kFused and the online
  // graph, the graph keeps the scans of the views it has not seen before only (where the robot
  // returns, the map has them), and Finish() gives its map, keyframes and landmarks as they
  // stand, the filter's beside them; kFused without the online graph needs every frame.
  bool keep_frames = true;
};

// The estimate of the run so far. The grid shares its tiles with the session's (copying is
// cheap); pose, trajectory and landmarks are in the grid's frame.
struct SessionSnapshot {
  std::size_t frames = 0;  // frames fed so far
  double timestamp_s = 0.0;
  frontend::Pose2 pose;  // of the last frame fed
  mapping::OccupancyGrid grid;
  std::vector<mapping::ContextLandmark> landmarks;
  // One pose per filter update so far (per frame for odometry), the last frame's pose last.
  std::vector<frontend::StampedPose> trajectory;
  // Method::kFused: the online graph's state. The pose is the graph's estimate of the last
  // keyframe composed with the filter's motion since, the grid the keyframes' scans at their
  // graph poses, the trajectory the graph's keyframes.
  bool fused = false;
  std::size_t graph_solves = 0;
  std::size_t loop_closures = 0;
  std::size_t keyframe_views = 0;  // keyframes that kept their scan (see keep_frames)
  std::size_t submaps = 0;
  backend::CrossCheck cross_check;  // the filter's keyframes against the graph's, at the last solve
};

// One map and what comes with it.
struct MapProduct {
  mapping::OccupancyGrid grid;
  std::vector<frontend::StampedPose> trajectory;  // one pose per frame, in frame order
  std::vector<mapping::ContextLandmark> landmarks;
  bool has_context = false;  // whether the method reads text (context.json is written)
};

// What Finish() produces: the map of the method, and for kFused the filter's own map beside it
// and the optimized pose graph, all in one frame (the map's: where the first frame's odometry
// put the robot).
struct SessionProduct {
  MapProduct map;
  std::optional<MapProduct> filter;         // kFused only
  std::optional<backend::PoseGraph> graph;  // kFused only, moved with the map (report: backend.moved_by)
  std::size_t frames = 0;
  double log_duration_s = 0.0;
  std::size_t odometry_steps_mirrored = 0;
  nlohmann::json filter_report;   // null without a filter
  nlohmann::json backend_report;  // null unless kFused
  nlohmann::json online_report;   // null unless kFused: what the online graph did
};

// Whether sessions made with 'a' and with 'b' compute the same thing while frames arrive (the
// same filter or dead reckoning, seed, threads and configuration), and so differ only in what
// Finish() does: the final placement of the scans, the backend and the fused map. A fused
// session with the online graph shares its run with none but its equals.
bool SharesFilterRun(const SessionOptions& a, const SessionOptions& b);

class SlamSession {
 public:
  // 'options' must be valid (SlamConfig::Validate).
  explicit SlamSession(const SessionOptions& options);
  ~SlamSession();
  SlamSession(const SlamSession&) = delete;
  SlamSession& operator=(const SlamSession&) = delete;

  // Feeds the next frame, in the order the log delivers them. Not after Finish().
  void AddFrame(const frontend::SensorFrame& frame);
  void AddFrame(frontend::SensorFrame&& frame);  // the same, taking the frame over

  // The estimate of the run so far; before any frame, an empty grid at the origin. Cheap
  // enough for a few calls per second (the fused grid is redrawn only after a re-solve).
  SessionSnapshot Snapshot();

  // The pose Snapshot() would give for the last frame, without the rest of the snapshot.
  frontend::Pose2 CurrentPose() const;

  // The final product from every frame fed: the filter's scans placed on its final map, and for
  // kFused the full offline backend solve and the fused map. An error when there was no frame,
  // or when the backend's final solve failed. The session takes no frames after it.
  frontend::Result<SessionProduct> Finish();
  // Finish() as a session made with 'options' would give it, which must share this session's
  // run (SharesFilterRun). A study finishes one filter run as several variants this way (in
  // processes forked after the last frame), e.g. contextslam, fused and fused without context.
  frontend::Result<SessionProduct> Finish(const SessionOptions& options);

  const SessionOptions& options() const { return options_; }
  std::size_t frames() const;
  // Filter updates so far (0 for kOdometry).
  std::size_t filter_updates() const;
  // HistoryTreeDepth() of the filter (mapping/rbpf.h); 0 for kOdometry.
  std::size_t filter_history_tree_depth() const;

 private:
  struct State;
  SessionOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace contextslam::pipeline
