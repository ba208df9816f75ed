#pragma once

// The contextSLAM Rao-Blackwellized particle filter: Section 3.4 and Algorithm 1 of
// Dworakowski et al., Robotics 2021, on top of GMapping's grid-based RBPF (Grisetti et al.,
// IEEE T-RO 2007). Per filter update and particle:
//   1. motion model: x⁺ ~ Pr(x | x_t−1, y)                          (MotionModel)
//   2. scan matching: x* = argmax over the particle's map (Eq. 8)    (ScanMatcher)
//   3. Gaussian proposal around x* weighted by laser × context ×
//      motion prior; new pose ~ N(μ, Σ); weight × n_μ (Eqs. 7, 10)   (GaussianProposal)
//      — or, if matching failed, x⁺ weighted by its likelihood
//   4. context EKFs: associate (Eq. 11), update (Eqs. 12–19)         (ContextMap)
//   5. the scan integrated into the particle's grid                  (InsertScan)
// then adaptive low-variance resampling when N_eff < threshold · N.
// Between updates every scan is matched against the best particle's map of the last update, and
// the motion of step 1 is these matched increments rather than raw odometry: a turn on the spot
// between two updates (0.5 rad) is tracked in small steps, which the narrow matcher basin
// follows, where raw odometry would start the matcher far outside it.
// With use_context = false, step 3 and 4 ignore text: a GMapping-equivalent filter.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "frontend/sensor_frame.h"
#include "mapping/gaussian_proposal.h"
#include "mapping/mapping_result.h"
#include "mapping/motion_model.h"
#include "mapping/particle.h"
#include "mapping/scan_inserter.h"
#include "mapping/scan_matcher.h"

namespace contextslam::mapping {

// The measurements behind these defaults: docs/tuning.md.
struct RbpfOptions {
  int particles = 30;
  bool use_context = true;
  // A filter update runs once the robot moved this far or turned this much (GMapping defaults).
  double linear_update_m = 1.0;
  double angular_update_rad = 0.5;
  // Resample when N_eff falls below this fraction of the particle count.
  double resample_threshold = 0.5;
  // GMapping's ogain: log weights are scaled by 1 / (observation_gain · particles) before
  // normalising.
  double observation_gain = 3.0;
  // Scan-matched odometry between updates (see above).
  bool match_between_updates = true;
  // Keep each frame's scan-matched motion and time (32 bytes a frame), so that Result() has a
  // pose for every frame. Off, Result() has the update poses and the last frame's, and a run of
  // hours holds nothing per frame.
  bool frame_poses = true;
  // A between-update match that moves the odometry prediction of its scan further than this is
  // rejected as the matcher sliding off; tighter gates lose loops on logs of slow scans and fast turns.
  double max_match_shift_m = 0.3;
  double max_match_turn_rad = 0.2;
  // A correction beyond small_match_shift_m / small_match_turn_rad must also raise the match
  // score by this factor over the odometry prediction's: sliding along a corridor barely
  // changes the score, a real correction does.
  double small_match_shift_m = 0.05;
  double small_match_turn_rad = 0.05;
  double large_match_score_gain = 1.1;
  // The between-update matches' linear odometry reliability (ScanMatcherOptions; 1/m²): high, as
  // a scan past the map's frontier would slide back onto mapped walls and the slides add up.
  double tracking_linear_odometry_reliability = 100.0;
  int threads = 1;
  std::uint64_t seed = 0;
  MotionModelOptions motion;
  ScanMatcherOptions matcher;
  GaussianProposalOptions proposal;
  ContextMapOptions context;
  OccupancyGridOptions grid;
  ScanInsertionOptions insertion;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// What one filter update did, for report.json.
struct RbpfUpdateRecord {
  std::size_t frame_index = 0;
  double effective_sample_size = 0.0;
  bool resampled = false;
  int failed_matches = 0;
  double seconds = 0.0;
};

class Rbpf {
 public:
  explicit Rbpf(const RbpfOptions& options);
  Rbpf(const Rbpf&) = delete;
  Rbpf& operator=(const Rbpf&) = delete;

  // Feeds the next frame; frames must come in time order.
  void ProcessFrame(const frontend::SensorFrame& frame);

  // The particle of highest weight.
  const Particle& BestParticle() const;
  // Drops every particle but the best, and with them their maps: for when no frame follows and
  // only the best particle is read (a large map's particles hold hundreds of MB).
  void KeepOnlyBestParticle();

  // The best particle's grid and one pose per frame fed: poses of filter updates from its
  // trajectory; poses of frames in between from scan-matched odometry, with the correction
  // found at the next update spread over them linearly in time. Without frame_poses, the poses
  // of the updates (UpdateTrajectory()), then the last frame's (CurrentPose()) when it was not
  // an update.
  MappingResult Result() const;

  // The best particle's pose at every filter update so far (the first frame counts as one),
  // oldest first: the poses Result() interpolates between.
  std::vector<frontend::StampedPose> UpdateTrajectory() const;
  // How many updates of the best particle's past are still held as a tree: those since the
  // last update every particle descends from (the past before it is plain poses). Bounded while
  // resampling keeps the particles' lineages meeting; the rest of the history costs 56 bytes an
  // update (and, with frame_poses, 32 bytes a frame).
  std::size_t HistoryTreeDepth() const;

  const std::vector<RbpfUpdateRecord>& updates() const { return updates_; }
  // Per frame fed: whether a filter update ran on it (the first frame counts as one).
  std::vector<bool> UpdateFrames() const;
  const ScanMatcher& matcher() const { return matcher_; }
  // The pose of the last frame fed in the best particle's map: at an update the best particle's
  // pose, between updates the scan-matched odometry since the last one.
  const frontend::Pose2& CurrentPose() const { return tracked_pose_; }
  std::size_t frames() const { return frame_count_; }
  // How many between-update scans the scan-matched odometry accepted.
  std::size_t tracked_matches() const { return tracked_matches_; }
  // Of those, how many were matched from the previous scan's pose against an odometry step
  // too large to correct (see TrackFrame).
  std::size_t tracked_against_odometry() const { return tracked_against_odometry_; }
  // Wall time spent matching between-update scans (the rest of the filter's time is in updates()).
  double tracking_seconds() const { return tracking_seconds_; }
  const std::vector<Particle>& particles() const { return particles_; }

 private:
  struct PendingObservation {
    // The detection, and the odometry pose at its own timestamp (interpolated between the
    // frames around it: a camera frame is not taken at a scan's time).
    frontend::ContextObservation observation;
    frontend::Pose2 odometry;  // odometry pose when it was seen
  };

  void Initialize(const frontend::SensorFrame& frame);
  void Update(const frontend::SensorFrame& frame);
  void UpdateParticle(Particle& particle, std::size_t particle_index, const frontend::Pose2& delta,
                      const frontend::LaserScan& scan, const PreparedScan& prepared,
                      const std::vector<frontend::ContextObservation>& context, int* failed) const;
  void ResampleIfNeeded(RbpfUpdateRecord& record);
  // Moves the past all particles share out of their tree into settled_ (its nodes freed): the
  // tree then holds only the updates since their latest common ancestor, so its size and the
  // depth its destruction recurses to stay bounded however long the run.
  void SettleSharedHistory();
  // The trajectory nodes of the best particle, oldest first: settled_ then its tree.
  std::vector<const TrajectoryNode*> BestHistory() const;
  // Moves tracked_pose_ by the odometry since the previous frame and refines it by matching
  // 'frame' against tracking_map_; when the odometry step is beyond the gates and no match near
  // it passes them, also matches from the previous frame's pose (docs/tuning.md).
  void TrackFrame(const frontend::SensorFrame& frame);
  // A between-update match from 'from', if it passes the gates above (a large correction must
  // beat the score at 'odometry_prediction' by large_match_score_gain; only then is it scored).
  std::optional<frontend::Pose2> TrackingMatch(const frontend::Pose2& from, const PreparedScan& prepared,
                                               const frontend::Pose2& odometry_prediction);
  void ResetTracking();

  RbpfOptions options_;
  // options_.threads worker threads, for the particles of an update and for the moves of a
  // between-update match.
  tbb::task_arena arena_;
  MotionModel motion_model_;
  ScanMatcher matcher_;
  ScanMatcher tracking_matcher_;  // matcher_ with the tracking odometry reliability
  std::vector<Particle> particles_;
  // The updates before the particles' latest common ancestor, oldest first (no parents).
  std::vector<TrajectoryNode> settled_;
  // Per frame: its scan-matched motion since the last update before it (at an update frame,
  // the motion since the previous update), and its time. Deques: a run of hours grows them
  // by a block at a time, not by copying the whole run into a vector twice its size.
  std::deque<frontend::Pose2> frame_motion_;  // with frame_poses only
  std::deque<double> frame_times_;            // with frame_poses only
  std::size_t frame_count_ = 0;
  double frame_time_ = 0.0;  // of the last frame fed
  frontend::Pose2 last_update_odometry_;
  // Scan-matched odometry: the robot's pose in the best particle's map, tracked scan by scan
  // since the last update, the best particle's pose and map at that update, and the odometry
  // of the previous frame.
  frontend::Pose2 tracked_pose_;
  frontend::Pose2 tracked_since_pose_;
  OccupancyGrid tracking_map_;
  frontend::Pose2 previous_frame_odometry_;
  double previous_frame_time_ = 0.0;
  std::size_t tracked_matches_ = 0;
  std::size_t tracked_against_odometry_ = 0;
  double tracking_seconds_ = 0.0;
  std::vector<PendingObservation> pending_context_;
  std::vector<RbpfUpdateRecord> updates_;
  std::size_t update_count_ = 0;
};

}  // namespace contextslam::mapping
