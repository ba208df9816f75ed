#include "backend/context_association.h"

#include <Eigen/LU>

namespace contextslam::backend {

Association ContextAssociator::Associate(const std::string& text, const Eigen::Vector2d& point_world,
                                         const Eigen::Matrix2d& covariance_world, double travel_m, int new_vertex_id,
                                         PoseGraph* graph) {
  Association best;
  bool found = false;
  bool near_same_text = false;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const LandmarkTrack& track = tracks_[i];
    if (track.text != text) continue;
    const XyVertex& landmark = graph->landmarks[track.vertex];
    const Eigen::Vector2d innovation = point_world - Eigen::Vector2d(landmark.x_m, landmark.y_m);
    near_same_text = near_same_text || innovation.norm() < options_.new_landmark_min_separation_m;
    // The landmark's own uncertainty: about one detection's, averaged over its observations.
    const double drift = options_.drift_per_m * (travel_m - track.last_seen_travel_m);
    const Eigen::Matrix2d s =
        covariance_world * (1.0 + 1.0 / track.observations) + drift * drift * Eigen::Matrix2d::Identity();
    const double d2 = innovation.dot(s.inverse() * innovation);
    if (d2 > options_.gate_mahalanobis_squared || (found && d2 >= best.mahalanobis_squared)) continue;
    found = true;
    best.track = i;
    best.mahalanobis_squared = d2;
  }
  if (!found && near_same_text) {
    best.dropped = true;
    return best;
  }
  if (!found) {
    graph->landmarks.push_back({new_vertex_id, point_world.x(), point_world.y()});
    tracks_.push_back({text, graph->landmarks.size() - 1, 1, travel_m});
    best.track = tracks_.size() - 1;
    best.new_landmark = true;
    return best;
  }
  LandmarkTrack& track = tracks_[best.track];
  best.loop_closure = travel_m - track.last_seen_travel_m >= options_.loop_min_distance_m;
  // Until the next solve, the landmark's estimate is the mean of its detections: the gate's
  // 1/n term above assumes as much.
  XyVertex& landmark = graph->landmarks[track.vertex];
  const double weight = 1.0 / (track.observations + 1);
  landmark.x_m += weight * (point_world.x() - landmark.x_m);
  landmark.y_m += weight * (point_world.y() - landmark.y_m);
  ++track.observations;
  track.last_seen_travel_m = travel_m;
  return best;
}

std::string ContextAssociationOptions::Validate() const {
  if (!(gate_mahalanobis_squared > 0.0)) return "gate_mahalanobis_squared must be positive";
  if (!(drift_per_m >= 0.0)) return "drift_per_m must not be negative";
  if (!(loop_min_distance_m >= 0.0)) return "loop_min_distance_m must not be negative";
  if (!(new_landmark_min_separation_m >= 0.0 && new_landmark_min_separation_m <= 100.0)) {
    return "new_landmark_min_separation_m must lie in [0, 100]";
  }
  return "";
}

}  // namespace contextslam::backend
