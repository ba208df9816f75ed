#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend/pose_graph.h"
#include "frontend/pose2.h"

namespace contextslam::backend {

struct ContextAssociationOptions {
  // Gate on the squared Mahalanobis distance of a detection to a landmark of the same text
  // (χ², 2 dof, 99 %).
  double gate_mahalanobis_squared = 9.21;
  // The estimate drifts while the robot travels: per metre travelled since a landmark was last
  // seen, this much standard deviation joins the gate's covariance, so a sign re-read after a
  // long excursion can still be recognised (and close the loop).
  double drift_per_m = 0.02;
  // A re-observation after travelling at least this far since the landmark was last seen is a
  // loop closure.
  double loop_min_distance_m = 10.0;
  // A detection that no landmark's gate takes, within this distance of a landmark of its text,
  // makes no new landmark and is dropped (Association::dropped): the estimate has drifted from
  // where the sign was mapped, and a second copy of it would stay. 0: every such detection
  // makes a landmark, so that two signs of one text a step apart stay two.
  double new_landmark_min_separation_m = 0.0;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// A text landmark of the graph: its vertex in PoseGraph::landmarks and its history.
struct LandmarkTrack {
  std::string text;
  std::size_t vertex = 0;  // index into PoseGraph::landmarks
  int observations = 0;
  double last_seen_travel_m = 0.0;
};

struct Association {
  std::size_t track = 0;  // index into the associator's tracks
  bool new_landmark = false;
  bool loop_closure = false;
  bool dropped = false;              // neither associated nor new (new_landmark_min_separation_m): no track
  double mahalanobis_squared = 0.0;  // of the chosen landmark (0 for a new one)
};

// Associates context detections with graph landmarks under the graph's current estimate
// (Eq. 11 of the paper, done again on the graph): among the landmarks with the detection's text,
// the one of smallest Mahalanobis distance inside the gate; else a new landmark, so two signs
// with the same text stay two landmarks when the geometry keeps them apart.
class ContextAssociator {
 public:
  explicit ContextAssociator(const ContextAssociationOptions& options) : options_(options) {}

  // A detection of 'text' at 'point_world' (the keyframe's estimate composed with the detection)
  // with covariance 'covariance_world', made after 'travel_m' metres of path. A new landmark is
  // appended to graph->landmarks with vertex id 'new_vertex_id'; an associated one moves to the
  // running mean of its detections (the next solve replaces it).
  Association Associate(const std::string& text, const Eigen::Vector2d& point_world,
                        const Eigen::Matrix2d& covariance_world, double travel_m, int new_vertex_id, PoseGraph* graph);

  const std::vector<LandmarkTrack>& tracks() const { return tracks_; }

 private:
  ContextAssociationOptions options_;
  std::vector<LandmarkTrack> tracks_;
};

}  // namespace contextslam::backend
