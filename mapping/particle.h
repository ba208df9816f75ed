#pragma once

#include <cstddef>
#include <memory>

#include "frontend/pose2.h"
#include "mapping/context_map.h"
#include "mapping/occupancy_grid.h"

namespace contextslam::mapping {

// One pose of a particle's trajectory. Particles that descend from one another share their
// common past: a tree of nodes, not a copied vector. The past that every particle shares is cut
// from the tree once it is known (Rbpf keeps it as plain poses): the parent is mutable for that.
struct TrajectoryNode {
  frontend::Pose2 pose;
  std::size_t frame_index = 0;
  double timestamp_s = 0.0;  // the frame's
  mutable std::shared_ptr<const TrajectoryNode> parent;
};

// A hypothesis of the RBPF (Eq. 2): the robot's pose, its trajectory, its occupancy grid and its
// context EKF bank. Copying one is cheap: the grid shares tiles, the context map and the
// trajectory are shared until changed.
struct Particle {
  frontend::Pose2 pose;
  double log_weight = 0.0;  // Σ log n_μ since the last resampling
  OccupancyGrid grid;
  std::shared_ptr<const ContextMap> context = std::make_shared<ContextMap>();
  std::shared_ptr<const TrajectoryNode> node;
};

}  // namespace contextslam::mapping
