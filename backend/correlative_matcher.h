#pragma once

#include <vector>

#include <Eigen/Core>

#include "backend/likelihood_field.h"
#include "frontend/pose2.h"

namespace contextslam::backend {

struct CorrelativeSearchOptions {
  // The window searched around the initial pose: ± these, in these steps.
  double window_m = 0.3;
  double window_rad = 0.1;
  double linear_step_m = 0.05;  // rounded to whole cells of the field
  double angular_step_rad = 0.01;
  // At least this fraction of the beams must end in known cells for a score to count.
  double min_known_fraction = 0.5;
};

struct CorrelativeMatch {
  frontend::Pose2 pose;
  // Mean field value over the beams that end in known cells, in [0, 1].
  double score = 0.0;
  bool ok = false;  // false when no candidate had enough beams in known cells
};

// Exhaustive search over the window (Olson 2009): every rotation of the end points 'points'
// (robot frame) and every translation on the lattice, scored on 'field'; the best candidate, or
// the first of equal ones (the lattice is walked in a fixed order: deterministic).
CorrelativeMatch SearchCorrelative(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                   const frontend::Pose2& initial, const CorrelativeSearchOptions& options);

}  // namespace contextslam::backend
