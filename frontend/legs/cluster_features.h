#pragma once

#include <array>
#include <string>
#include <vector>

#include "frontend/laser_scan.h"
#include "frontend/legs/scan_clusters.h"

namespace contextslam::frontend::legs {

// The geometric features of one cluster (after Arras et al. 2007 and Leigh et al. 2015), in the
// order the classifier reads them. Lengths in metres.
enum Feature : int {
  kPoints = 0,          // number of beams
  kWidth,               // distance from the first to the last point
  kLength,              // length of the polyline through the points
  kLinearity,           // RMS distance of the points to their best-fit line
  kCircularity,         // RMS distance of the points to their best-fit circle
  kRadius,              // radius of that circle (capped at kMaxRadiusM)
  kMeanCurvature,       // mean signed curvature of point triples, positive when bulging toward the laser
  kBoundaryRegularity,  // standard deviation of the distances between neighbouring points
  kSpread,              // RMS distance of the points to their centroid
  kDistance,            // range of the centroid
  kJumpBefore,          // range of the beam before the cluster minus the cluster's first range
  kJumpAfter,           // the same after the cluster's last point
  kFeatureCount
};

using ClusterFeatures = std::array<float, kFeatureCount>;

constexpr double kMaxRadiusM = 5.0;  // a fitted "circle" larger than this is a line
constexpr double kMaxJumpM = 5.0;    // jumps to a no-return or past the scan's end count as this

// The names of the features, in Feature order ("points", "width", ...).
const std::vector<std::string>& FeatureNames();

// The features of 'cluster', a cluster of 'scan' (ClusterScan).
ClusterFeatures ComputeFeatures(const LaserScan& scan, const ScanCluster& cluster);

// Best-fit circle of 'points' (algebraic fit, Kasa 1976): centre and radius; radius capped at
// kMaxRadiusM for (nearly) collinear points. Needs three points.
struct CircleFit {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = kMaxRadiusM;
  double rms_m = 0.0;
};
CircleFit FitCircle(const std::vector<Eigen::Vector2d>& points);

}  // namespace contextslam::frontend::legs
