#include "backend/online_fusion.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "backend/edge_models.h"
#include "backend/odometry_calibration.h"
#include "backend/scan_closure_search.h"
#include "backend/scan_loop_closure.h"

namespace contextslam::backend {
namespace {

Se2Edge MotionEdge(int from, int to, const frontend::Pose2& motion, const RelativeEdgeNoise& noise) {
  return {from, to, motion.x_m, motion.y_m, motion.theta_rad, RelativeInformation(motion, noise)};
}

// Calibrating the odometry's noise to the log needs this many keyframe pairs, and is no longer
// revised after 'kCalibrationKeyframes' keyframes: by then the median it rests on is settled.
constexpr std::size_t kCalibrationPairs = 20;
constexpr std::size_t kCalibrationKeyframes = 200;

}  // namespace

struct OnlineFusion::LoopEdge {
  ConstraintId id = 0;
  bool landmark = false;
  std::size_t added_before_solve = 0;  // solves_ when it was added
};

OnlineFusion::OnlineFusion(const FusionOptions& options, const mapping::ScanMatcher& matcher,
                           const mapping::OccupancyGridOptions& grid_options,
                           const mapping::ScanInsertionOptions& insertion_options, bool lifelong,
                           std::unique_ptr<GraphSolver> solver)
    : options_(options),
      matcher_(matcher),
      grid_options_(grid_options),
      insertion_options_(insertion_options),
      lifelong_(lifelong),
      solver_(solver ? std::move(solver) : std::make_unique<CeresGraphSolver>("online graph")),
      associator_([&] {
        ContextAssociationOptions context = options.context;
        if (lifelong) context.new_landmark_min_separation_m = options.online_lifelong_same_text_separation_m;
        return context;
      }()) {
  options_.odometry_edges = options.online_odometry_edges;
}

OnlineFusion::~OnlineFusion() = default;

frontend::Result<bool> OnlineFusion::AddFrame(const frontend::SensorFrame& frame, const frontend::Pose2& filter_pose,
                                              const std::vector<frontend::Pose2>* update_poses) {
  const std::size_t f = frames_fed_++;
  assert((f > 0 || update_poses != nullptr) && "the first frame is the filter's first update");
  recent_frames_.push_back(frame);
  last_filter_pose_ = {frame.timestamp_s, filter_pose};
  recent_filter_poses_.push_back(last_filter_pose_);
  if (update_poses != nullptr) {
    assert(update_poses->size() == keyframe_frames_.size() + 1 && "one pose per update");
    FollowBestParticle(*update_poses);
    AddKeyframe(f, *update_poses);
    const std::size_t k = keyframe_frames_.size() - 1;
    if (options_.scan_closures.enabled) {
      BuildCompletedSubmap();
      if (k % static_cast<std::size_t>(std::max(1, options_.scan_closures.keyframe_stride)) == 0) AddScanClosures(k);
    }
  }
  if (options_.context_closures) AddDetections(f);
  DropOldFrames();
  const std::size_t every = static_cast<std::size_t>(std::max(0, options_.online_resolve_every_keyframes));
  if (closure_since_solve_ || (every > 0 && keyframes_since_solve_ >= every)) return Solve();
  return true;
}

void OnlineFusion::FollowBestParticle(const std::vector<frontend::Pose2>& update_poses) {
  // Keyframe 0 is the filter's start, the same in every particle.
  std::vector<bool> moved(keyframe_filter_poses_.size(), false);
  bool any = false;
  for (std::size_t k = 1; k < keyframe_filter_poses_.size(); ++k) {
    const frontend::Pose2& was = keyframe_filter_poses_[k];
    const frontend::Pose2& now = update_poses[k];
    moved[k] = was.x_m != now.x_m || was.y_m != now.y_m || was.theta_rad != now.theta_rad;
    any = any || moved[k];
  }
  if (!any) return;
  // Each moved keyframe keeps the graph's correction of it (graph ∘ filter⁻¹) and takes the new
  // particle's pose under it: without loop closures the graph is then the new particle's chain
  // at once, not only after the next solve.
  PoseGraph& graph = solver_->graph();
  for (std::size_t k = 1; k < keyframe_filter_poses_.size(); ++k) {
    if (!moved[k]) continue;
    const frontend::Pose2 correction = ToPose(graph.poses[k]).Compose(keyframe_filter_poses_[k].Inverse());
    const frontend::Pose2 moved_pose = correction.Compose(update_poses[k]);
    graph.poses[k].x_m = moved_pose.x_m;
    graph.poses[k].y_m = moved_pose.y_m;
    graph.poses[k].yaw_rad = moved_pose.theta_rad;
    keyframe_filter_poses_[k] = update_poses[k];
  }
  for (std::size_t k = 1; k < keyframe_filter_poses_.size(); ++k) {
    if (!moved[k] && !moved[k - 1]) continue;
    const frontend::Pose2 motion = keyframe_filter_poses_[k - 1].Between(keyframe_filter_poses_[k]);
    solver_->ReplaceConstraint(filter_edges_[k],
                               MotionEdge(static_cast<int>(k - 1), static_cast<int>(k), motion, options_.relative));
    ++rebuilt_edges_;
  }
}

void OnlineFusion::AddKeyframe(std::size_t frame, const std::vector<frontend::Pose2>& update_poses) {
  const frontend::Pose2& filter_pose = update_poses.back();
  const std::size_t k = keyframe_frames_.size();
  const int id = static_cast<int>(k);
  const frontend::SensorFrame& sensors = RecentFrame(frame);
  keyframe_frames_.push_back(frame);
  keyframe_stamps_.push_back(sensors.timestamp_s);
  keyframe_odometry_.push_back(sensors.odometry.pose);
  keyframe_fed_poses_.push_back(last_filter_pose_.pose);
  keyframe_filter_poses_.push_back(filter_pose);
  if (k == 0) {
    travel_.push_back(0.0);
    filter_edges_.push_back(0);  // none: keyframe 0 has no predecessor
    // The gauge: the graph starts where the filter does.
    solver_->AddPose({0, filter_pose.x_m, filter_pose.y_m, filter_pose.theta_rad}, true);
    keyframe_scans_.push_back(std::make_shared<const frontend::LaserScan>(sensors.scan));
    kept_view_keyframes_.push_back(k);
    return;
  }
  const frontend::Pose2 motion = keyframe_filter_poses_[k - 1].Between(filter_pose);
  travel_.push_back(travel_.back() + std::hypot(motion.x_m, motion.y_m));
  // Warm start: the new keyframe continues from the latest estimate of the one before.
  const frontend::Pose2 guess = ToPose(solver_->graph().poses[k - 1]).Compose(motion);
  solver_->AddPose({id, guess.x_m, guess.y_m, guess.theta_rad}, false);
  filter_edges_.push_back(solver_->AddConstraint(MotionEdge(id - 1, id, motion, options_.relative)));
  if (options_.odometry_edges) {
    const frontend::Pose2 odometry = keyframe_odometry_[k - 1].Between(keyframe_odometry_[k]);
    odometry_edges_.push_back(solver_->AddConstraint(MotionEdge(id - 1, id, odometry, OdometryNoise())));
  }
  ++keyframes_since_solve_;
  if (lifelong_ && RevisitsKeptView(k)) {
    keyframe_scans_.push_back(nullptr);
    ++thinned_keyframes_;
  } else {
    keyframe_scans_.push_back(std::make_shared<const frontend::LaserScan>(sensors.scan));
    kept_view_keyframes_.push_back(k);
  }
}

bool OnlineFusion::RevisitsKeptView(std::size_t k) const {
  const PoseGraph& graph = solver_->graph();
  const frontend::Pose2 here = ToPose(graph.poses[k]);
  for (std::size_t j : kept_view_keyframes_) {
    if (travel_[k] - travel_[j] < options_.scan_closures.min_travel_m) break;  // kept in path order
    const frontend::Pose2 there = ToPose(graph.poses[j]);
    if (std::hypot(there.x_m - here.x_m, there.y_m - here.y_m) <= options_.online_revisit_radius_m &&
        std::abs(frontend::NormalizeAngle(there.theta_rad - here.theta_rad)) <= options_.online_revisit_heading_rad) {
      return true;
    }
  }
  return false;
}

RelativeEdgeNoise OnlineFusion::OdometryNoise() const {
  RelativeEdgeNoise noise = options_.odometry;
  noise.sigma_xy_m *= odometry_noise_scale_;
  noise.sigma_xy_per_m *= odometry_noise_scale_;
  return noise;
}

void OnlineFusion::CalibrateOdometry() {
  if (!options_.odometry_edges || !options_.calibrate_odometry) return;
  if (keyframe_frames_.size() < kCalibrationPairs + 1 || keyframe_frames_.size() > kCalibrationKeyframes) return;
  const double scale = std::clamp(
      OdometryTranslationNoiseScale(keyframe_odometry_, keyframe_fed_poses_, options_.odometry, kCalibrationPairs),
      options_.odometry_scale_min, options_.odometry_scale_max);
  if (std::abs(scale - odometry_noise_scale_) <= 0.05 * odometry_noise_scale_) return;
  odometry_noise_scale_ = scale;
  const RelativeEdgeNoise noise = OdometryNoise();
  for (std::size_t i = 0; i < odometry_edges_.size(); ++i) {
    const std::size_t k = i + 1;  // the edge into keyframe k
    const frontend::Pose2 odometry = keyframe_odometry_[k - 1].Between(keyframe_odometry_[k]);
    solver_->ReplaceConstraint(odometry_edges_[i],
                               MotionEdge(static_cast<int>(k - 1), static_cast<int>(k), odometry, noise));
  }
}

void OnlineFusion::AddDetections(std::size_t frame) {
  if (RecentFrame(frame).context.empty()) return;
  const std::size_t k = keyframe_frames_.size() - 1;  // detections hang on the latest keyframe
  const frontend::Pose2 keyframe_pose = keyframe_fed_poses_[k];
  const frontend::Pose2 estimate = ToPose(solver_->graph().poses[k]);
  const Eigen::Matrix2d r_world = Eigen::Rotation2Dd(estimate.theta_rad).toRotationMatrix();
  for (const frontend::ContextObservation& o : RecentFrame(frame).context) {
    const frontend::Pose2 offset =
        keyframe_pose.Between(PoseAtTime(recent_filter_poses_, frame - recent_first_, o.timestamp_s));
    const KeyframeDetection d =
        DetectionInKeyframe(o.position_m, offset, options_.context_noise, options_.detection_floor_m);
    const Eigen::Matrix2d covariance_world = r_world * d.covariance * r_world.transpose();
    const Association a = associator_.Associate(o.text, estimate.TransformPoint(d.point), covariance_world, travel_[k],
                                                next_landmark_id_, &solver_->graph());
    if (a.dropped) continue;
    if (a.new_landmark) {
      ++next_landmark_id_;
      landmark_information_.push_back(Eigen::Matrix2d::Zero());
      landmark_edges_.emplace_back();
    }
    const Eigen::Matrix2d information_world = covariance_world.inverse();
    landmark_information_[a.track] += information_world;
    const int landmark_id = solver_->graph().landmarks[associator_.tracks()[a.track].vertex].id;
    Se2XyEdge edge{static_cast<int>(k), landmark_id, d.point.x(), d.point.y(), d.covariance.inverse()};
    edge.robust = true;
    const ConstraintId id = solver_->AddConstraint(edge);
    if (lifelong_) KeepDetectionsBounded(a.track, id, information_world);
    if (a.loop_closure) {
      loop_edges_.push_back({id, true, solves_});
      ++closures_;
      closure_since_solve_ = true;  // a re-read sign: solve at once, so the snapshot is corrected
    }
  }
}

void OnlineFusion::KeepDetectionsBounded(std::size_t track, ConstraintId id, const Eigen::Matrix2d& information) {
  auto& edges = landmark_edges_[track];
  edges.emplace_back(id, information);
  const std::size_t cap = static_cast<std::size_t>(std::max(2, options_.online_lifelong_detections_per_landmark));
  if (edges.size() <= cap) return;
  // The first half is where the landmark was mapped; of the latest, the oldest goes.
  const auto oldest_latest = edges.begin() + static_cast<std::ptrdiff_t>(cap / 2);
  const ConstraintId removed = oldest_latest->first;
  solver_->RemoveConstraint(removed);
  landmark_information_[track] -= oldest_latest->second;
  edges.erase(oldest_latest);
  // A loop edge waiting to be judged is gone, not accepted.
  loop_edges_.erase(
      std::remove_if(loop_edges_.begin(), loop_edges_.end(), [removed](const LoopEdge& e) { return e.id == removed; }),
      loop_edges_.end());
}

void OnlineFusion::BuildCompletedSubmap() {
  const std::size_t span = static_cast<std::size_t>(std::max(1, options_.submaps.keyframes));
  const std::size_t first = next_submap_first_;
  if (keyframe_frames_.size() < first + span + 1) return;
  next_submap_first_ = first + span;
  // A stretch that mostly came back to views the map holds would be a copy of older submaps.
  std::size_t new_views = 0;
  for (std::size_t k = first + 1; k <= first + span; ++k) new_views += keyframe_scans_[k] != nullptr ? 1 : 0;
  if (2 * new_views <= span) return;
  std::vector<std::size_t> keyframes;  // in recent_frames_
  for (std::size_t k = first; k <= first + span; ++k) keyframes.push_back(keyframe_frames_[k] - recent_first_);
  SubmapOptions submap_options = options_.submaps;
  submap_options.threads = 1;
  std::vector<Submap> built =
      BuildSubmaps(recent_frames_, recent_filter_poses_, keyframes, submap_options, grid_options_, insertion_options_);
  assert(built.size() == 1);
  built.front().first_keyframe = first;
  built.front().last_keyframe = first + span;
  submaps_.push_back(std::move(built.front()));
}

void OnlineFusion::DropOldFrames() {
  if (keyframe_frames_.empty()) return;
  // The submap being built reads its frames from its first keyframe's on; detections at a
  // frame read the filter's pose of the frame before.
  const std::size_t from =
      options_.scan_closures.enabled ? keyframe_frames_[next_submap_first_] : keyframe_frames_.back();
  const std::size_t keep_from = from > 0 ? from - 1 : 0;
  if (keep_from <= recent_first_) return;
  const auto drop = static_cast<std::ptrdiff_t>(keep_from - recent_first_);
  recent_frames_.erase(recent_frames_.begin(), recent_frames_.begin() + drop);
  recent_filter_poses_.erase(recent_filter_poses_.begin(), recent_filter_poses_.begin() + drop);
  recent_first_ = keep_from;
}

void OnlineFusion::AddScanClosures(std::size_t k) {
  const ScanLoopClosureOptions& o = options_.scan_closures;
  const PoseGraph& graph = solver_->graph();
  const frontend::Pose2 query = ToPose(graph.poses[k]);
  // Drift is counted along the path: the online graph keeps no loop ties.
  const std::vector<ClosureCandidate> candidates =
      FindClosureCandidates(submaps_, k, query, travel_, {}, o, [&](std::size_t j) { return ToPose(graph.poses[j]); });
  if (candidates.empty()) return;
  const mapping::PreparedScan scan = mapping::PrepareScan(RecentFrame(keyframe_frames_[k]).scan, matcher_.options());
  const Eigen::Matrix3d information =
      Eigen::Vector3d(1.0 / (o.sigma_xy_m * o.sigma_xy_m), 1.0 / (o.sigma_xy_m * o.sigma_xy_m),
                      1.0 / (o.sigma_yaw_rad * o.sigma_yaw_rad))
          .asDiagonal();
  for (const ClosureCandidate& candidate : candidates) {
    Submap& submap = submaps_[candidate.submap];
    const frontend::Pose2 anchor = ToPose(graph.poses[submap.first_keyframe]);
    const auto match = MatchScanToSubmap(submap, scan, anchor.Between(query), candidate.drift_travel, matcher_, o);
    if (!match) continue;
    const frontend::Pose2& z = match->pose_in_anchor;
    Se2Edge edge{static_cast<int>(submap.first_keyframe), static_cast<int>(k), z.x_m, z.y_m, z.theta_rad, information};
    edge.robust = true;
    loop_edges_.push_back({solver_->AddConstraint(edge), false, solves_});
    ++closures_;
    // Solve at once only when the closure moves the estimate.
    const frontend::Pose2 now = anchor.Between(query);
    const Eigen::Vector3d e(now.x_m - z.x_m, now.y_m - z.y_m, frontend::NormalizeAngle(now.theta_rad - z.theta_rad));
    closure_since_solve_ = closure_since_solve_ || e.dot(information * e) > options_.outlier_chi2_pose;
  }
}

frontend::Result<bool> OnlineFusion::Solve() {
  CalibrateOdometry();
  // A loop closure can move the whole loop, far from the warm start: it gets the final solve's
  // iterations (it stops as soon as it converges); a scheduled solve only follows the new chain.
  GraphOptimizerOptions resolve = options_.solver;
  if (!closure_since_solve_) resolve.max_iterations = options_.resolve_iterations;
  const std::size_t window = static_cast<std::size_t>(std::max(1, options_.online_lifelong_window_keyframes));
  const std::size_t keyframes = keyframe_frames_.size();
  if (lifelong_ && keyframes > window) resolve.hold_poses_below_id = static_cast<int>(keyframes - window);
  resolve.landmark_covariances = false;
  auto solved = solver_->Solve(resolve);
  if (!solved) return solved.error();
  ++solves_;
  keyframes_since_solve_ = 0;
  closure_since_solve_ = false;
  // A loop edge is judged once a solve after the one it came before had the chance to settle it.
  std::vector<ConstraintId> judged;
  for (const LoopEdge& edge : loop_edges_) {
    if (edge.added_before_solve + 2 <= solves_) judged.push_back(edge.id);
  }
  const std::vector<double> chi2 = solver_->ChiSquared(judged);
  std::size_t j = 0;
  std::vector<LoopEdge> kept;
  for (const LoopEdge& edge : loop_edges_) {
    if (edge.added_before_solve + 2 > solves_) {
      kept.push_back(edge);
      continue;
    }
    const double limit = edge.landmark ? options_.outlier_chi2_landmark : options_.outlier_chi2_pose;
    if (chi2[j++] > limit) {
      solver_->RemoveConstraint(edge.id);
      ++removed_outliers_;
      if (lifelong_ && edge.landmark) {
        for (auto& track_edges : landmark_edges_) {  // the cap counts live edges only
          track_edges.erase(std::remove_if(track_edges.begin(), track_edges.end(),
                                           [&](const auto& kept) { return kept.first == edge.id; }),
                            track_edges.end());
        }
      }
    } else if (!lifelong_) {
      kept.push_back(edge);  // judged again at every solve
    }
  }
  loop_edges_ = std::move(kept);
  std::vector<frontend::Pose2> graph_poses;
  for (const Se2Vertex& v : solver_->graph().poses) graph_poses.push_back(ToPose(v));
  cross_check_ = CompareTrajectories(keyframe_filter_poses_, graph_poses, options_.cross_check);
  return true;
}

frontend::Result<bool> OnlineFusion::SolveWhole() {
  GraphOptimizerOptions whole = options_.solver;
  whole.landmark_covariances = false;
  auto solved = solver_->Solve(whole);
  if (!solved) return solved.error();
  ++solves_;
  return true;
}

frontend::Pose2 OnlineFusion::CorrectedPose() const {
  if (keyframe_frames_.empty()) return {};
  const std::size_t k = keyframe_frames_.size() - 1;
  const frontend::Pose2 since = keyframe_fed_poses_[k].Between(last_filter_pose_.pose);
  return ToPose(solver_->graph().poses[k]).Compose(since);
}

std::vector<frontend::StampedPose> OnlineFusion::KeyframeTrajectory() const {
  std::vector<frontend::StampedPose> trajectory;
  trajectory.reserve(keyframe_frames_.size());
  for (std::size_t k = 0; k < keyframe_frames_.size(); ++k) {
    trajectory.push_back({keyframe_stamps_[k], ToPose(solver_->graph().poses[k])});
  }
  return trajectory;
}

std::vector<mapping::ContextLandmark> OnlineFusion::Landmarks() const {
  std::vector<mapping::ContextLandmark> landmarks;
  const PoseGraph& graph = solver_->graph();
  for (std::size_t t = 0; t < associator_.tracks().size(); ++t) {
    const LandmarkTrack& track = associator_.tracks()[t];
    const XyVertex& v = graph.landmarks[track.vertex];
    landmarks.push_back({track.text, {v.x_m, v.y_m}, landmark_information_[t].inverse(), track.observations});
  }
  return landmarks;
}

}  // namespace contextslam::backend
