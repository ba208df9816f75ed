#pragma once

// The backend while the robot drives. A keyframe at every particle-filter update; between
// consecutive keyframes an edge from the best particle's motion and one from the wheel
// odometry; text detections associated with graph landmarks as they arrive (a re-reading after
// an excursion closes a loop); the scans of each run of keyframes form a submap that later
// keyframes are matched against (scan loop closures). The graph is re-solved, warm-started, every
// few keyframes and at once after a loop closure.
//
// Following a particle filter whose best particle changes: every keyframe keeps the best
// particle's pose at it, and at each update the poses of the new best particle's trajectory
// replace them; the filter edges whose two ends moved are rebuilt from the new poses (detections
// and odometry edges do not depend on the particle). The graph thus always holds the motion of
// the particle the filter currently believes. After each solve, loop edges whose χ² is beyond
// the outlier thresholds are removed, and the filter's keyframes are cross-checked against the
// graph's.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "backend/context_association.h"
#include "backend/cross_check.h"
#include "backend/edge_models.h"
#include "backend/fusion.h"
#include "backend/graph_solver.h"
#include "backend/submaps.h"
#include "frontend/sensor_frame.h"
#include "frontend/trajectory_io.h"
#include "mapping/context_ekf.h"
#include "mapping/scan_matcher.h"

namespace contextslam::backend {

class OnlineFusion {
 public:
  // 'frames' is the caller's list of every frame so far; it must outlive this and only grow.
  // 'solver' defaults to a CeresGraphSolver.
  OnlineFusion(const FusionOptions& options, const mapping::ScanMatcher& matcher,
               const mapping::OccupancyGridOptions& grid_options,
               const mapping::ScanInsertionOptions& insertion_options, const std::vector<frontend::SensorFrame>* frames,
               std::unique_ptr<GraphSolver> solver = nullptr);
  ~OnlineFusion();
  OnlineFusion(const OnlineFusion&) = delete;
  OnlineFusion& operator=(const OnlineFusion&) = delete;

  // The newest frame of 'frames' (frames must be added in order, each once) with the filter's
  // pose of it. When the filter updated on it (and for the first frame), 'update_poses' holds the
  // best particle's pose at every update so far, this frame's last; otherwise it is null.
  // Returns an error only when a solve fails.
  frontend::Result<bool> AddFrame(const frontend::Pose2& filter_pose, const std::vector<frontend::Pose2>* update_poses);

  // The last frame's pose: the graph's last keyframe composed with the filter's motion since.
  frontend::Pose2 CorrectedPose() const;
  // The keyframes' stamps and graph poses.
  std::vector<frontend::StampedPose> KeyframeTrajectory() const;
  const std::vector<std::size_t>& keyframe_frames() const { return keyframe_frames_; }
  // The landmarks at their graph positions; the covariance is that of their detections'
  // combined information (the keyframes' own uncertainty left out).
  std::vector<mapping::ContextLandmark> Landmarks() const;
  const PoseGraph& graph() const { return solver_->graph(); }

  std::size_t solves() const { return solves_; }
  std::size_t loop_closures() const { return closures_; }
  std::size_t removed_outliers() const { return removed_outliers_; }
  std::size_t rebuilt_edges() const { return rebuilt_edges_; }
  const CrossCheck& cross_check() const { return cross_check_; }
  // Rises with every change of the keyframes' graph poses by a solve.
  std::size_t revision() const { return solves_; }

 private:
  struct LoopEdge;
  void AddKeyframe(std::size_t frame, const std::vector<frontend::Pose2>& update_poses);
  void FollowBestParticle(const std::vector<frontend::Pose2>& update_poses);
  void AddDetections(std::size_t frame);
  void AddScanClosures(std::size_t k);
  void BuildCompletedSubmap();
  frontend::Result<bool> Solve();
  // The odometry edges' noise at the calibrated scale, and that scale revised from the
  // keyframes so far (FusionOptions::calibrate_odometry), the edges rebuilt when it changed.
  RelativeEdgeNoise OdometryNoise() const;
  void CalibrateOdometry();

  FusionOptions options_;
  const mapping::ScanMatcher& matcher_;
  mapping::OccupancyGridOptions grid_options_;
  mapping::ScanInsertionOptions insertion_options_;
  const std::vector<frontend::SensorFrame>& frames_;
  std::unique_ptr<GraphSolver> solver_;
  ContextAssociator associator_;

  std::vector<frontend::StampedPose> frame_filter_poses_;  // per frame fed
  std::vector<std::size_t> keyframe_frames_;
  std::vector<frontend::Pose2> keyframe_filter_poses_;  // the best particle's, as last told
  std::vector<double> travel_;                          // path length at each keyframe
  std::vector<ConstraintId> filter_edges_;              // keyframe k-1 → k, at k (none at 0)
  std::vector<ConstraintId> odometry_edges_;            // keyframe k-1 → k, at k - 1
  double odometry_noise_scale_ = 1.0;
  std::vector<Submap> submaps_;
  std::vector<LoopEdge> loop_edges_;
  std::vector<Eigen::Matrix2d> landmark_information_;  // per track: Σ of its detections' information
  int next_landmark_id_ = 1 << 24;                     // above any keyframe id
  std::size_t keyframes_since_solve_ = 0;
  bool closure_since_solve_ = false;
  std::size_t solves_ = 0;
  std::size_t closures_ = 0;
  std::size_t removed_outliers_ = 0;
  std::size_t rebuilt_edges_ = 0;
  CrossCheck cross_check_;
};

}  // namespace contextslam::backend
