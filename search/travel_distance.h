#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "search/traversability.h"

namespace contextslam::search {

// Path lengths from one start over the traversable cells (Dijkstra, 8-connected), to rank
// goals by travel time without planning a path to each.
class TravelDistanceField {
 public:
  TravelDistanceField(const TraversabilityMap& map, const Eigen::Vector2d& start_m);
  // Path length from the start to 'p', metres; +infinity when unreachable.
  double DistanceM(const Eigen::Vector2d& p) const;
  // The cell path from the start to 'p' (cell centres), empty when unreachable.
  std::vector<Eigen::Vector2d> PathTo(const Eigen::Vector2d& p) const;

 private:
  const TraversabilityMap* map_;
  cv::Mat1f distance_m_;
};

}  // namespace contextslam::search
