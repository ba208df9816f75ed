#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "frontend/laser_scan.h"

namespace contextslam::frontend::legs {

// A run of neighbouring beams that hit one surface (a leg, a stretch of wall, a box).
struct ScanCluster {
  std::size_t first_beam = 0;             // inclusive
  std::size_t last_beam = 0;              // inclusive
  std::vector<Eigen::Vector2d> points_m;  // laser frame, one per beam first_beam..last_beam

  std::size_t size() const { return points_m.size(); }
  Eigen::Vector2d Centroid() const;
};

struct ClusterOptions {
  // Neighbouring points closer than max(min_gap_m, gap_beams · range · angle_increment) stay in
  // one cluster: beams at range r land r·Δθ apart on a surface facing the laser, so the fixed
  // part separates near objects and the scaled part keeps far walls whole.
  double min_gap_m = 0.13;
  double gap_beams = 2.5;
  // A wall seen at a grazing angle has points far apart; a point is still on it when its range
  // is within this of where the line through the two previous points crosses its beam (plus
  // continuation_ratio of the spacing of those two points, for their noise). After a single
  // point, the next point is tested against the line through that point and this one.
  double continuation_tolerance_m = 0.04;
  double continuation_ratio = 0.1;
  // Shorter runs are dropped (the features need three points).
  std::size_t min_beams = 3;
};

// Splits 'scan' into clusters at range jumps, no-returns and invalid beams, in beam order.
// Runs shorter than options.min_beams are not returned.
std::vector<ScanCluster> ClusterScan(const LaserScan& scan, const ClusterOptions& options = ClusterOptions());

// The laser-frame point of beam 'i' of 'scan'.
Eigen::Vector2d BeamPoint(const LaserScan& scan, std::size_t i);

}  // namespace contextslam::frontend::legs
