#pragma once

#include <string>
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

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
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

// The same search, keeping the best 'count' candidates, best first (equal scores in the
// lattice's order).
std::vector<CorrelativeMatch> SearchCorrelativeBest(const LikelihoodField& field,
                                                    const std::vector<Eigen::Vector2d>& points,
                                                    const frontend::Pose2& initial,
                                                    const CorrelativeSearchOptions& options, std::size_t count);

// A window too wide to search exhaustively at the field's resolution, in two levels: a lattice
// 'pooled_cells' apart scored on 'pooled' (field.MaxPooled(pooled_cells): upper bounds for the
// cells of each block), then the fine lattice within the best 'candidates' blocks, in order of
// their bound until the bound falls to the best fine score. Not exact: the candidates kept limit
// it, and a score is a mean over the beams in known cells, which a pooled block can lower by
// counting a beam the fine field leaves out. Rotations at options.angular_step_rad on both levels.
CorrelativeMatch SearchWide(const LikelihoodField& field, const LikelihoodField& pooled, int pooled_cells,
                            const std::vector<Eigen::Vector2d>& points, const frontend::Pose2& initial,
                            const CorrelativeSearchOptions& options, std::size_t candidates);

}  // namespace contextslam::backend
