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
//
// It keeps what it reads of the frames itself: the frames since the submap it is building, and
// each keyframe's scan. Lifelong (a robot mapping for hours), it bounds what grows with time:
// a keyframe that comes back to where an older keyframe kept its scan keeps none (it stays in
// the graph, but is not drawn), and a submap is built only where most of its keyframes kept
// theirs, so memory grows with the area seen; and
// its re-solves move only the latest keyframes (FusionOptions::online_lifelong_window_keyframes),
// and a landmark keeps a bounded number of its detections
// (FusionOptions::online_lifelong_detections_per_landmark), so their cost does not grow with the
// hours driven: a loop closure then corrects the window, not the whole loop, until SolveWhole().
// A loop edge is judged once, not at every solve.

#include <cstddef>
#include <memory>
#include <utility>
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
  // 'lifelong': see above. 'solver' defaults to a CeresGraphSolver.
  OnlineFusion(const FusionOptions& options, const mapping::ScanMatcher& matcher,
               const mapping::OccupancyGridOptions& grid_options,
               const mapping::ScanInsertionOptions& insertion_options, bool lifelong = false,
               std::unique_ptr<GraphSolver> solver = nullptr);
  ~OnlineFusion();
  OnlineFusion(const OnlineFusion&) = delete;
  OnlineFusion& operator=(const OnlineFusion&) = delete;

  // The next frame, in order, with the filter's pose of it. When the filter updated on it (and
  // for the first frame), 'update_poses' holds the best particle's pose at every update so far,
  // this frame's last; otherwise it is null. Returns an error only when a solve fails.
  frontend::Result<bool> AddFrame(const frontend::SensorFrame& frame, const frontend::Pose2& filter_pose,
                                  const std::vector<frontend::Pose2>* update_poses);

  // Solves the whole graph to convergence (what a lifelong graph's re-solves do not), e.g. when the
  // robot stops. An error when the solve fails.
  frontend::Result<bool> SolveWhole();

  // The last frame's pose: the graph's last keyframe composed with the filter's motion since.
  frontend::Pose2 CorrectedPose() const;
  // The keyframes' stamps and graph poses.
  std::vector<frontend::StampedPose> KeyframeTrajectory() const;
  const std::vector<std::size_t>& keyframe_frames() const { return keyframe_frames_; }
  // Keyframe k's scan; null for one thinned as a revisit (lifelong).
  const frontend::LaserScan* KeyframeScan(std::size_t k) const { return keyframe_scans_[k].get(); }
  std::size_t thinned_keyframes() const { return thinned_keyframes_; }
  std::size_t submaps() const { return submaps_.size(); }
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
  // Whether keyframe k returns to where an older keyframe kept its scan (lifelong).
  bool RevisitsKeptView(std::size_t k) const;
  void AddDetections(std::size_t frame);
  // Lifelong: adds detection edge 'id' (of world information 'information') to the track's, and
  // removes one when it has too many.
  void KeepDetectionsBounded(std::size_t track, ConstraintId id, const Eigen::Matrix2d& information);
  void AddScanClosures(std::size_t k);
  void BuildCompletedSubmap();
  // Forgets the frames before the one the next submap starts with (and the frame before it).
  void DropOldFrames();
  const frontend::SensorFrame& RecentFrame(std::size_t frame) const { return recent_frames_[frame - recent_first_]; }
  frontend::Result<bool> Solve();
  // The odometry edges' noise at the calibrated scale, and that scale revised from the
  // keyframes so far (FusionOptions::calibrate_odometry), the edges rebuilt when it changed.
  RelativeEdgeNoise OdometryNoise() const;
  void CalibrateOdometry();

  FusionOptions options_;
  const mapping::ScanMatcher& matcher_;
  mapping::OccupancyGridOptions grid_options_;
  mapping::ScanInsertionOptions insertion_options_;
  bool lifelong_;
  std::unique_ptr<GraphSolver> solver_;
  ContextAssociator associator_;

  // The frames from recent_first_ on, and the filter's pose of each as it was fed.
  std::size_t frames_fed_ = 0;
  std::size_t recent_first_ = 0;
  std::vector<frontend::SensorFrame> recent_frames_;
  std::vector<frontend::StampedPose> recent_filter_poses_;
  frontend::StampedPose last_filter_pose_;
  std::vector<std::size_t> keyframe_frames_;
  std::vector<double> keyframe_stamps_;
  std::vector<std::shared_ptr<const frontend::LaserScan>> keyframe_scans_;  // null: thinned
  std::vector<frontend::Pose2> keyframe_odometry_;                          // the wheel odometry at each keyframe
  std::vector<frontend::Pose2> keyframe_fed_poses_;                         // the filter's pose of it as fed
  std::vector<frontend::Pose2> keyframe_filter_poses_;                      // the best particle's, as last told
  std::vector<std::size_t> kept_view_keyframes_;                            // the keyframes that kept their scan
  std::size_t thinned_keyframes_ = 0;
  std::size_t next_submap_first_ = 0;         // the first keyframe of the submap being built
  std::vector<double> travel_;                // path length at each keyframe
  std::vector<ConstraintId> filter_edges_;    // keyframe k-1 → k, at k (none at 0)
  std::vector<ConstraintId> odometry_edges_;  // keyframe k-1 → k, at k - 1
  double odometry_noise_scale_ = 1.0;
  std::vector<Submap> submaps_;
  std::vector<LoopEdge> loop_edges_;
  std::vector<Eigen::Matrix2d> landmark_information_;  // per track: Σ of its detections' information
  // Per track, lifelong: its detection edges and their information in the world frame.
  std::vector<std::vector<std::pair<ConstraintId, Eigen::Matrix2d>>> landmark_edges_;
  int next_landmark_id_ = 1 << 24;  // above any keyframe id
  std::size_t keyframes_since_solve_ = 0;
  bool closure_since_solve_ = false;
  std::size_t solves_ = 0;
  std::size_t closures_ = 0;
  std::size_t removed_outliers_ = 0;
  std::size_t rebuilt_edges_ = 0;
  CrossCheck cross_check_;
};

}  // namespace contextslam::backend
