#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "search/traversability.h"

namespace contextslam::search {

struct PlannerOptions {
  // OMPL planner in R²: "informed-rrtstar", "rrtstar" or "prmstar".
  std::string planner = "informed-rrtstar";
  // Sampling stops after this many iterations (deterministic), or after this much wall time, a
  // bound against a planner that never ends, set far above what the iterations take (about
  // 40 ms on a store) so that a busy machine does not change the path; an exact solution is
  // required.
  int max_iterations = 3000;
  double max_time_s = 10.0;
  double goal_tolerance_m = 0.15;
  std::uint32_t seed = 1;  // same inputs and seed, same path
};

using Path = std::vector<Eigen::Vector2d>;  // waypoints, grid frame, start first

// A path from 'start' to 'goal' through traversable space, simplified (shortcuts, then
// smoothing); none when no path was found in the budget. Start or goal not traversable: the
// nearest traversable point within 0.5 m is used, else none.
std::optional<Path> PlanPath(const TraversabilityMap& map, const Eigen::Vector2d& start_m,
                             const Eigen::Vector2d& goal_m, const PlannerOptions& options = {});

// Whether the part of 'path' from waypoint 'from_index' on, and the segment leading to it,
// crosses space that is no longer traversable in 'map' (a person stepped in, the map changed).
bool PathBlocked(const TraversabilityMap& map, const Path& path, std::size_t from_index);

}  // namespace contextslam::search
