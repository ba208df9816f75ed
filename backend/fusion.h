#pragma once

// The pose-graph backend run over the particle filter's result: keyframes of the best
// particle's trajectory, relative-pose edges from its scan-matched motion, text landmarks with
// range-bearing detections (loop closures when a sign is read again after an excursion), scan
// loop closures against submaps of earlier keyframes, an incremental re-solve every few
// keyframes warm-started from the last solution and a final full solve; then every scan's pose
// from the optimized keyframes, and a cross-check of the filter against the graph.

#include <cstddef>
#include <string>
#include <vector>

#include "backend/context_association.h"
#include "backend/cross_check.h"
#include "backend/edge_models.h"
#include "backend/graph_optimizer.h"
#include "backend/keyframes.h"
#include "backend/loop_closures.h"
#include "backend/pose_graph.h"
#include "backend/scan_loop_closure.h"
#include "backend/submaps.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/context_ekf.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

// The measurements behind these defaults: docs/tuning.md.
struct FusionOptions {
  KeyframeOptions keyframes;
  // The filter's motion between keyframes (its proposal covariance is of a particle's absolute
  // pose in its own map, not of this motion, and frames between filter updates have none).
  RelativeEdgeNoise relative;
  // Share (1: off) of a filter edge's translational information kept along directions the scans
  // do not fix (MatchInformationShare): along a corridor the odometry edge then holds the motion.
  double degenerate_match_floor = 0.3;
  // A second edge between consecutive keyframes, from the wheel odometry: noisy but unbiased, it
  // holds the scale where the filter's matches drift the same way in every loop (corridors).
  bool odometry_edges = true;
  RelativeEdgeNoise odometry = WheelOdometryNoise();
  // Scale the odometry's translational noise by what this log shows (OdometryTranslationNoiseScale),
  // within [min, max]: wheel odometry differs by robot and floor.
  bool calibrate_odometry = true;
  double odometry_scale_min = 0.25;
  double odometry_scale_max = 4.0;
  SubmapOptions submaps;
  ScanLoopClosureOptions scan_closures;
  bool context_closures = true;
  ContextAssociationOptions context;
  mapping::ContextSensorNoise context_noise;  // σ_r, σ_θ of the detections
  // A floor on a detection's position noise, in every direction: close under a sign r·σ_θ would
  // claim millimetres, but where a text is read on a sign varies by the sign's extent.
  double detection_floor_m = 0.1;
  // Re-solve after this many new keyframes (0: only the final solve), warm-started, for at most
  // resolve_iterations: a re-solve only places the next queries, the final solve converges.
  int resolve_every_keyframes = 50;
  int resolve_iterations = 5;
  // The online graph (OnlineFusion), whose keyframes are the filter's updates, about twice as
  // far apart: re-solved after this many of them (resolve_iterations), and at once after a loop
  // closure that moves it (with up to solver.max_iterations: the loop may move far).
  int online_resolve_every_keyframes = 10;
  // Odometry edges in the online graph too. Off: there the filter's chain is the better motion,
  // and averaging the odometry in drifts the latest pose (docs/pipeline.md has the figures).
  bool online_odometry_edges = false;
  // A lifelong online graph (a session that keeps no frames, for a robot that maps for hours)
  // keeps no scan of a keyframe within this distance and heading of an older keyframe
  // that kept its own, scan_closures.min_travel_m of path or more before: the map holds that
  // view already. 0.5 m is well inside the submaps' reach, so a thinned stretch still closes
  // loops against the kept ones.
  double online_revisit_radius_m = 0.5;
  double online_revisit_heading_rad = 0.5;
  // And its scheduled re-solves move only this many of the latest keyframes (the older ones held
  // where they are): 30 re-solves' worth, far more than the filter's particles still disagree on.
  int online_lifelong_window_keyframes = 300;
  // And each of its landmarks keeps at most this many detection edges: the first half, where it
  // was mapped, and the latest (a sign passed every lap would otherwise add edges for ever).
  int online_lifelong_detections_per_landmark = 40;
  // And a detection that no landmark's gate takes, this close to a landmark of its text, makes no
  // new landmark (ContextAssociationOptions::new_landmark_min_separation_m): with the past held,
  // the window's drift from where a sign was mapped would otherwise copy the sign lap after lap.
  // The filter's rbpf.context.min_same_text_separation_m.
  double online_lifelong_same_text_separation_m = 1.0;
  // The loss on loop-closure edges (context and scan); the relative-pose edges have none.
  GraphOptimizerOptions solver = [] {
    GraphOptimizerOptions o;
    o.robust_loss = RobustLoss::kCauchy;
    o.landmark_covariances = true;
    return o;
  }();
  // A loop edge whose final χ² exceeds these (99 % for 3 and 2 degrees of freedom) is reported
  // as an outlier: the robust loss let it go.
  double outlier_chi2_pose = 11.34;
  double outlier_chi2_landmark = 9.21;
  CrossCheckOptions cross_check;
  // Submaps and the scan matches of one query run in parallel; the result does not depend on it.
  int threads = 1;
  std::string Validate() const;  // empty when valid, else "<field> <reason>" (backend/fusion_options.cc)
};

struct FusionResult {
  PoseGraph graph;                                  // the final, optimized graph
  std::vector<std::size_t> keyframe_frames;         // frame index of each pose vertex (id = position)
  std::vector<frontend::StampedPose> trajectory;    // one optimized pose per frame
  std::vector<mapping::ContextLandmark> landmarks;  // at the optimized positions, marginal covariances
  std::vector<LoopClosure> closures;
  std::size_t context_edges = 0;
  std::size_t scan_closure_attempts = 0;
  std::size_t resolves = 0;
  double odometry_noise_scale = 1.0;  // the odometry edges' translational noise, times the model's
  OptimizationSummary final_solve;
  CrossCheck cross_check;
  // Wall time of the stages, seconds.
  double submaps_s = 0.0;
  double graph_s = 0.0;  // keyframes, loop-closure search and the incremental re-solves
  double final_solve_s = 0.0;
};

// Runs the backend over 'frames' and the filter's per-frame poses 'filter_trajectory'.
// Deterministic. 'matcher' refines scan closures.
frontend::Result<FusionResult> FuseFilterResult(const std::vector<frontend::SensorFrame>& frames,
                                                const std::vector<frontend::StampedPose>& filter_trajectory,
                                                const mapping::ScanMatcher& matcher,
                                                const mapping::OccupancyGridOptions& grid_options,
                                                const mapping::ScanInsertionOptions& insertion_options,
                                                const FusionOptions& options);

// One pose per frame from the optimized keyframes: a frame between keyframes a and b is placed
// by the filter's motion from each, the two blended linearly by frame count.
std::vector<frontend::StampedPose> InterpolateFromKeyframes(const std::vector<frontend::StampedPose>& filter_trajectory,
                                                            const std::vector<std::size_t>& keyframe_frames,
                                                            const std::vector<Se2Vertex>& keyframe_poses);

}  // namespace contextslam::backend
