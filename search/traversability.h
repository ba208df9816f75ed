#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "search/grid_raster.h"

namespace contextslam::search {

struct TraversabilityOptions {
  double robot_radius_m = 0.25;
  double safety_margin_m = 0.1;  // kept between the robot's edge and an obstacle
  bool unknown_is_free = false;  // unknown cells block by default
};

// Where the robot's centre may be: free cells farther than robot radius + margin from every
// occupied cell (and unknown cell, unless unknown_is_free), from OpenCV's distance transform.
class TraversabilityMap {
 public:
  TraversabilityMap(GridRaster raster, const TraversabilityOptions& options = {});

  const GridRaster& raster() const { return raster_; }
  // Distance from point 'p' (grid frame, metres) to the nearest blocking cell; 0 outside.
  double ClearanceM(const Eigen::Vector2d& p) const;
  bool IsTraversable(const Eigen::Vector2d& p) const;
  // Whether every point of the segment a–b is traversable (every pixel it touches is checked).
  bool SegmentTraversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // The traversable cell centre nearest 'p' within 'radius_m', or false.
  bool NearestTraversable(const Eigen::Vector2d& p, double radius_m, Eigen::Vector2d* out) const;
  double required_clearance_m() const { return options_.robot_radius_m + options_.safety_margin_m; }

 private:
  GridRaster raster_;
  TraversabilityOptions options_;
  cv::Mat1f clearance_m_;  // per pixel
};

}  // namespace contextslam::search
