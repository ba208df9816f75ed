#pragma once

#include <vector>

#include <Eigen/Core>

#include "search/grid_raster.h"

namespace contextslam::search {

struct FrontierOptions {
  int min_size_cells = 8;  // smaller clusters are dropped (noise at the edge of a scan)
  // Unknown cells this close (cells) to an occupied one are not frontier cells: a wall seen at a
  // grazing angle has gaps through which the unknown inside a shelf touches the free floor,
  // and driving there shows nothing new. 0 keeps them (Yamauchi's definition).
  int wall_reach_cells = 1;
};

// A cluster of frontier cells: unknown cells with a free 4-neighbour (Yamauchi 1997),
// 8-connected.
struct Frontier {
  std::vector<Eigen::Vector2d> cells_m;  // cell centres, grid frame
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  // The free cell next to the cluster that is nearest its centroid: where to drive to see it.
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
};

std::vector<Frontier> FindFrontiers(const GridRaster& raster, const FrontierOptions& options = {});

// Frontier goals that failed: after 'failures_to_blacklist' failures within 'radius_m' of a
// goal, goals there are skipped for 'duration_s'.
class FrontierBlacklist {
 public:
  struct Options {
    int failures_to_blacklist = 2;
    double radius_m = 0.5;
    double duration_s = 60.0;
  };
  explicit FrontierBlacklist(const Options& options) : options_(options) {}
  FrontierBlacklist() : FrontierBlacklist(Options{}) {}
  void ReportFailure(const Eigen::Vector2d& goal_m, double time_s);
  bool IsBlacklisted(const Eigen::Vector2d& goal_m, double time_s) const;
  // Forgets every failure.
  void Clear() { failures_.clear(); }

 private:
  struct Failure {
    Eigen::Vector2d goal_m;
    double time_s;
  };
  Options options_;
  std::vector<Failure> failures_;
};

}  // namespace contextslam::search
