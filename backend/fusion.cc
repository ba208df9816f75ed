#include "backend/fusion.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "backend/edge_models.h"
#include "backend/graph_solver.h"
#include "backend/graph_travel.h"
#include "backend/odometry_calibration.h"
#include "backend/scan_closure_search.h"
#include "mapping/scan_degeneracy.h"

namespace contextslam::backend {
namespace {

Eigen::Matrix2d Rotation(double theta) { return Eigen::Rotation2Dd(theta).toRotationMatrix(); }

// Cumulative path length of the filter's trajectory at each keyframe.
std::vector<double> TravelAtKeyframes(const std::vector<frontend::StampedPose>& trajectory,
                                      const std::vector<std::size_t>& keyframes) {
  std::vector<double> travel;
  travel.reserve(keyframes.size());
  double total = 0.0;
  std::size_t frame = 0;
  for (std::size_t k : keyframes) {
    for (; frame < k; ++frame) {
      total += std::hypot(trajectory[frame + 1].pose.x_m - trajectory[frame].pose.x_m,
                          trajectory[frame + 1].pose.y_m - trajectory[frame].pose.y_m);
    }
    travel.push_back(total);
  }
  return travel;
}

std::vector<std::pair<std::size_t, std::size_t>> SubmapKeyframes(const std::vector<Submap>& submaps) {
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (const Submap& submap : submaps) ranges.emplace_back(submap.first_keyframe, submap.last_keyframe);
  return ranges;
}

// The graph under construction and where its loop edges sit in it.
class GraphBuilder {
 public:
  GraphBuilder(const std::vector<frontend::SensorFrame>& frames, const std::vector<frontend::StampedPose>& filter,
               const mapping::ScanMatcher& matcher, std::vector<Submap> submaps, const FusionOptions& options,
               FusionResult* result)
      : frames_(frames),
        filter_(filter),
        matcher_(matcher),
        submaps_(std::move(submaps)),
        options_(options),
        result_(result),
        graph_(result->graph),
        keyframes_(result->keyframe_frames),
        travel_(TravelAtKeyframes(filter, keyframes_)),
        associator_(options.context),
        next_landmark_id_(static_cast<int>(keyframes_.size())),
        loop_ties_(SubmapKeyframes(submaps_), keyframes_.size()),
        prematcher_(options.scan_closures, matcher, options.threads) {}

  void AddKeyframe(std::size_t k) {
    const frontend::Pose2 filter_pose = filter_[keyframes_[k]].pose;
    const bool weigh_by_surfaces = options_.degenerate_match_floor < 1.0;
    const int stride = std::max(1, options_.scan_closures.keyframe_stride);
    const bool query_closures = options_.scan_closures.enabled && k % static_cast<std::size_t>(stride) == 0;
    // A query keyframe's scan was prepared with its query.
    const ClosureQuery* prepared = prematcher_.Get(k);
    Eigen::Matrix2d spread = 0.5 * Eigen::Matrix2d::Identity();
    if (weigh_by_surfaces) {
      spread = mapping::SurfaceNormalSpread(
          prepared != nullptr ? prepared->scan.end_points
                              : mapping::PrepareScan(frames_[keyframes_[k]].scan, matcher_.options()).end_points);
    }
    if (k == 0) {
      graph_.poses.push_back({0, filter_pose.x_m, filter_pose.y_m, filter_pose.theta_rad});
      graph_.fixed_ids.insert(0);  // the gauge: the graph starts where the filter does
    } else {
      const frontend::Pose2 motion = filter_[keyframes_[k - 1]].pose.Between(filter_pose);
      // Warm start: the new keyframe continues from the latest solution of the one before.
      const frontend::Pose2 guess = ToPose(graph_.poses[k - 1]).Compose(motion);
      const int id = static_cast<int>(k);
      graph_.poses.push_back({id, guess.x_m, guess.y_m, guess.theta_rad});
      Eigen::Matrix3d information = RelativeInformation(motion, options_.relative);
      if (weigh_by_surfaces) {
        // The filter's motion is only as good along a direction as its scan matches were: in a
        // corridor, not at all along it. The two keyframes' surfaces, in k - 1's frame (the
        // edge's), set how much of the information is left each way.
        const Eigen::Matrix2d r = Rotation(motion.theta_rad);
        const Eigen::Matrix2d both = 0.5 * (previous_spread_ + r * spread * r.transpose());
        information.topLeftCorner<2, 2>() =
            information(0, 0) * mapping::MatchInformationShare(both, options_.degenerate_match_floor);
      }
      graph_.pose_edges.push_back({id - 1, id, motion.x_m, motion.y_m, motion.theta_rad, information});
      if (options_.odometry_edges) {
        const frontend::Pose2 odometry =
            frames_[keyframes_[k - 1]].odometry.pose.Between(frames_[keyframes_[k]].odometry.pose);
        graph_.pose_edges.push_back({id - 1, id, odometry.x_m, odometry.y_m, odometry.theta_rad,
                                     RelativeInformation(odometry, options_.odometry)});
      }
    }
    previous_spread_ = spread;
    if (options_.context_closures) AddDetections(k);
    if (query_closures) AddScanClosures(k);
  }

  // Matches the scan-closure queries of keyframes [first, last] ahead of time (ClosurePrematcher):
  // until the graph is next solved, a keyframe's pose is its predecessor's composed with the
  // filter's motion, and AddKeyframe takes their results as it would have computed them.
  void PrepareQueries(std::size_t first, std::size_t last) {
    prematcher_.Drop();
    const ScanLoopClosureOptions& o = options_.scan_closures;
    if (!o.enabled || first > last) return;
    std::vector<frontend::Pose2> predicted;  // keyframes first … last
    auto pose_of = [&](std::size_t j) {
      return j < graph_.poses.size() ? ToPose(graph_.poses[j]) : predicted[j - first];
    };
    for (std::size_t k = first; k <= last; ++k) {
      const frontend::Pose2 filter_pose = filter_[keyframes_[k]].pose;
      predicted.push_back(k == 0 ? filter_pose
                                 : pose_of(k - 1).Compose(filter_[keyframes_[k - 1]].pose.Between(filter_pose)));
    }
    const bool grows = o.drift_m_per_m > 0.0 || o.drift_rad_per_m > 0.0;
    auto query_of = [&](std::size_t k) {
      ClosureQuery query;
      query.scan = mapping::PrepareScan(frames_[keyframes_[k]].scan, matcher_.options());
      query.pose = predicted[k - first];
      const std::vector<double> along = MayWiden(k, o) && grows && o.drift_through_closures
                                            ? loop_ties_.TravelFrom(travel_, k)
                                            : std::vector<double>{};
      query.candidates = FindClosureCandidates(submaps_, k, query.pose, travel_, along, o, pose_of);
      return query;
    };
    prematcher_.Prepare(first, last, query_of, pose_of, &submaps_);
  }

  void DropPreparedQueries() { prematcher_.Drop(); }

  // Marks the loop edges whose final χ² the robust loss let go.
  void RecordClosureErrors() {
    MarkOutliers(graph_, options_.outlier_chi2_pose, options_.outlier_chi2_landmark, &result_->closures);
  }

  const std::vector<LandmarkTrack>& tracks() const { return associator_.tracks(); }

  // Whether a closure from a widened search came since the last call. The graph should then be
  // solved at once, so that the next keyframes' searches start from the estimate it corrected.
  bool TakeResolveWanted() { return std::exchange(resolve_wanted_, false); }

 private:
  void AddDetections(std::size_t k) {
    const std::size_t frame = keyframes_[k];
    const frontend::Pose2 filter_pose = filter_[frame].pose;
    const frontend::Pose2 estimate = ToPose(graph_.poses[k]);
    for (const frontend::ContextObservation& o : frames_[frame].context) {
      // The detection in the keyframe's frame: the robot moved a little since the camera saw it.
      const frontend::Pose2 offset = filter_pose.Between(PoseAtTime(filter_, frame, o.timestamp_s));
      const KeyframeDetection d =
          DetectionInKeyframe(o.position_m, offset, options_.context_noise, options_.detection_floor_m);
      const Eigen::Vector2d& point = d.point;
      const Eigen::Matrix2d& covariance = d.covariance;
      const Eigen::Matrix2d r_world = Rotation(estimate.theta_rad);
      const Association a =
          associator_.Associate(o.text, estimate.TransformPoint(point), r_world * covariance * r_world.transpose(),
                                travel_[k], next_landmark_id_, &graph_);
      if (a.dropped) continue;  // ContextAssociationOptions::new_landmark_min_separation_m
      if (a.new_landmark) ++next_landmark_id_;
      const int landmark_id = graph_.landmarks[associator_.tracks()[a.track].vertex].id;
      Se2XyEdge edge{static_cast<int>(k), landmark_id, point.x(), point.y(), covariance.inverse()};
      edge.robust = true;
      graph_.landmark_edges.push_back(edge);
      ++result_->context_edges;
      if (a.loop_closure) {
        result_->closures.push_back({LoopClosureKind::kContext, edge.pose_id, landmark_id, o.text,
                                     a.mahalanobis_squared, graph_.landmark_edges.size() - 1});
      }
    }
  }

  // Adds the closures PrepareQueries found for keyframe k.
  void AddScanClosures(std::size_t k) {
    const ScanLoopClosureOptions& o = options_.scan_closures;
    const ClosureQuery* prepared = prematcher_.Get(k);
    assert(prepared != nullptr && "PrepareQueries covers every keyframe before it is added");
    assert(prepared->pose.x_m == graph_.poses[k].x_m && prepared->pose.y_m == graph_.poses[k].y_m &&
           prepared->pose.theta_rad == graph_.poses[k].yaw_rad && "no solve since the query was prepared");
    const std::vector<ClosureCandidate>& candidates = prepared->candidates;
    const std::vector<std::optional<ScanClosure>>& matches = prepared->matches;
    if (candidates.empty()) return;
    result_->scan_closure_attempts += candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (!matches[i]) continue;
      const Submap& submap = submaps_[candidates[i].submap];
      const frontend::Pose2& z = matches[i]->pose_in_anchor;
      const Eigen::Matrix3d information =
          Eigen::Vector3d(1.0 / (o.sigma_xy_m * o.sigma_xy_m), 1.0 / (o.sigma_xy_m * o.sigma_xy_m),
                          1.0 / (o.sigma_yaw_rad * o.sigma_yaw_rad))
              .asDiagonal();
      Se2Edge edge{
          static_cast<int>(submap.first_keyframe), static_cast<int>(k), z.x_m, z.y_m, z.theta_rad, information};
      edge.robust = true;
      graph_.pose_edges.push_back(edge);
      result_->closures.push_back(
          {LoopClosureKind::kScan, edge.from_id, edge.to_id, "", matches[i]->score, graph_.pose_edges.size() - 1});
      if (matches[i]->widened) {
        // Solve at once only when the closure moves the estimate: one that agrees with it
        // changes nothing the next queries start from.
        const frontend::Pose2 now = ToPose(graph_.poses[submap.first_keyframe]).Between(ToPose(graph_.poses[k]));
        const Eigen::Vector3d e(now.x_m - z.x_m, now.y_m - z.y_m,
                                frontend::NormalizeAngle(now.theta_rad - z.theta_rad));
        resolve_wanted_ = resolve_wanted_ || e.dot(information * e) > options_.outlier_chi2_pose;
      }
      loop_ties_.AddClosure(k, candidates[i].submap);
    }
  }

  const std::vector<frontend::SensorFrame>& frames_;
  const std::vector<frontend::StampedPose>& filter_;
  const mapping::ScanMatcher& matcher_;
  std::vector<Submap> submaps_;
  const FusionOptions& options_;
  FusionResult* result_;
  PoseGraph& graph_;
  const std::vector<std::size_t>& keyframes_;
  std::vector<double> travel_;
  ContextAssociator associator_;
  int next_landmark_id_;
  bool resolve_wanted_ = false;
  LoopTies loop_ties_;            // the scan closures so far, for the travel along the graph
  ClosurePrematcher prematcher_;  // queries of the keyframes up to the next solve
  Eigen::Matrix2d previous_spread_ = 0.5 * Eigen::Matrix2d::Identity();  // the last keyframe's SurfaceNormalSpread
};

}  // namespace

std::vector<frontend::StampedPose> InterpolateFromKeyframes(const std::vector<frontend::StampedPose>& filter_trajectory,
                                                            const std::vector<std::size_t>& keyframe_frames,
                                                            const std::vector<Se2Vertex>& keyframe_poses) {
  std::vector<frontend::StampedPose> trajectory;
  trajectory.reserve(filter_trajectory.size());
  std::size_t a = 0;  // the keyframe at or before the frame
  for (std::size_t f = 0; f < filter_trajectory.size(); ++f) {
    while (a + 1 < keyframe_frames.size() && keyframe_frames[a + 1] <= f) ++a;
    const frontend::StampedPose& frame = filter_trajectory[f];
    const frontend::StampedPose& ka = filter_trajectory[keyframe_frames[a]];
    const frontend::Pose2 from_a = ToPose(keyframe_poses[a]).Compose(ka.pose.Between(frame.pose));
    if (keyframe_frames[a] == f || a + 1 == keyframe_frames.size()) {
      trajectory.push_back({frame.timestamp_s, from_a});
      continue;
    }
    const frontend::StampedPose& kb = filter_trajectory[keyframe_frames[a + 1]];
    const frontend::Pose2 from_b = ToPose(keyframe_poses[a + 1]).Compose(kb.pose.Between(frame.pose));
    // By frame count, as the filter spreads its corrections (log stamps may step back).
    const double t =
        static_cast<double>(f - keyframe_frames[a]) / static_cast<double>(keyframe_frames[a + 1] - keyframe_frames[a]);
    trajectory.push_back({frame.timestamp_s, frontend::Interpolate(from_a, from_b, t)});
  }
  return trajectory;
}

frontend::Result<FusionResult> FuseFilterResult(const std::vector<frontend::SensorFrame>& frames,
                                                const std::vector<frontend::StampedPose>& filter_trajectory,
                                                const mapping::ScanMatcher& matcher,
                                                const mapping::OccupancyGridOptions& grid_options,
                                                const mapping::ScanInsertionOptions& insertion_options,
                                                const FusionOptions& options_in) {
  FusionResult result;
  if (filter_trajectory.empty() || filter_trajectory.size() != frames.size()) {
    return frontend::InputError{"backend", 0, "the filter's trajectory must hold one pose per frame"};
  }
  result.keyframe_frames = SelectKeyframes(filter_trajectory, frames, options_in.keyframes);
  FusionOptions options = options_in;
  if (options.odometry_edges && options.calibrate_odometry) {
    result.odometry_noise_scale =
        std::clamp(OdometryTranslationNoiseScale(frames, filter_trajectory, result.keyframe_frames, options.odometry),
                   options.odometry_scale_min, options.odometry_scale_max);
    options.odometry.sigma_xy_m *= result.odometry_noise_scale;
    options.odometry.sigma_xy_per_m *= result.odometry_noise_scale;
  }
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); };
  auto start = Clock::now();
  std::vector<Submap> submaps;
  if (options.scan_closures.enabled) {
    SubmapOptions submap_options = options.submaps;
    submap_options.threads = options.threads;
    submaps = BuildSubmaps(frames, filter_trajectory, result.keyframe_frames, submap_options, grid_options,
                           insertion_options);
  }
  result.submaps_s = since(start);
  start = Clock::now();
  GraphBuilder builder(frames, filter_trajectory, matcher, std::move(submaps), options, &result);
  GraphOptimizerOptions resolve = options.solver;
  resolve.max_iterations = options.resolve_iterations;
  resolve.landmark_covariances = false;
  const std::size_t keyframe_count = result.keyframe_frames.size();
  const std::size_t every = static_cast<std::size_t>(std::max(0, options.resolve_every_keyframes));
  std::size_t prepared_until = 0;  // the scan-closure queries of keyframes before this are prepared
  for (std::size_t k = 0; k < keyframe_count; ++k) {
    if (k >= prepared_until) {
      // Up to the next scheduled solve, which moves the poses the queries start from.
      std::size_t last = keyframe_count - 1;
      if (every > 0) last = std::min(last, std::max<std::size_t>(1, (k + every - 1) / every) * every);
      builder.PrepareQueries(k, last);
      prepared_until = last + 1;
    }
    builder.AddKeyframe(k);
    const bool wanted = builder.TakeResolveWanted();
    if (every > 0 && k > 0 && (wanted || k % every == 0)) {
      auto solved = SolveUsable(resolve, "backend", &result.graph);
      if (!solved) return solved.error();
      ++result.resolves;
      if (wanted) prepared_until = k + 1;  // a solve off the schedule: prepare afresh
    }
  }
  builder.DropPreparedQueries();
  result.graph_s = since(start);
  start = Clock::now();
  auto solved = SolveUsable(options.solver, "backend", &result.graph);
  if (!solved) return solved.error();
  result.final_solve = solved.value();
  result.final_solve_s = since(start);
  builder.RecordClosureErrors();

  for (const LandmarkTrack& track : builder.tracks()) {
    const XyVertex& v = result.graph.landmarks[track.vertex];
    mapping::ContextLandmark landmark{track.text, {v.x_m, v.y_m}, Eigen::Matrix2d::Identity(), track.observations};
    const auto covariance = result.final_solve.landmark_covariances.find(v.id);
    if (covariance != result.final_solve.landmark_covariances.end()) landmark.covariance = covariance->second;
    result.landmarks.push_back(landmark);
  }
  result.trajectory = InterpolateFromKeyframes(filter_trajectory, result.keyframe_frames, result.graph.poses);
  std::vector<frontend::Pose2> filter_keyframes, graph_keyframes;
  for (std::size_t k = 0; k < result.keyframe_frames.size(); ++k) {
    filter_keyframes.push_back(filter_trajectory[result.keyframe_frames[k]].pose);
    graph_keyframes.push_back(ToPose(result.graph.poses[k]));
  }
  result.cross_check = CompareTrajectories(filter_keyframes, graph_keyframes, options.cross_check);
  return result;
}

}  // namespace contextslam::backend
