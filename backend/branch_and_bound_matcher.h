#pragma once

// A scan-to-map search over a window far too wide for a lattice: after hundreds of metres of
// drift a revisit can lie tens of metres and many degrees from where the graph puts it.
// Branch and bound over a pyramid of max-pooled likelihood fields (Olson 2009, Hess et al.
// 2016's FastCorrelativeScanMatcher2D): a block of 2^h × 2^h translations is scored on the
// field pooled over 2^h cells, which bounds every translation in it, and only blocks whose
// bound beats the best full-resolution score found so far are split.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend/correlative_matcher.h"
#include "backend/likelihood_field.h"
#include "frontend/pose2.h"

namespace contextslam::backend {

// A field and its max-pooled copies: level h pools 2^h cells (level 0 is a copy of the field).
class FieldPyramid {
 public:
  FieldPyramid(const LikelihoodField& field, int depth);

  int depth() const { return static_cast<int>(levels_.size()) - 1; }
  const LikelihoodField& level(int h) const { return levels_[static_cast<std::size_t>(h)]; }

 private:
  std::vector<LikelihoodField> levels_;
};

struct GlobalSearchOptions {
  // The window searched around the initial pose: ± these.
  double window_m = 10.0;
  double window_rad = 0.5;
  // Rotations this far apart; 0: so that the farthest point moves by at most one cell between
  // two of them (Hess et al. 2016).
  double angular_step_rad = 0.0;
  // Candidates scoring at most this are not reported (and their blocks not split): the score is
  // the mean field value over all points, unknown cells counting 0, in [0, 1].
  double min_score = 0.5;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

// The best pose within the window on the lattice of the field's cells and the angular step,
// exactly: the same as scoring every candidate, ties going to the first rotation, then row by
// row (lowest y, then lowest x). ok = false when none scores above options.min_score. Any
// window works with any depth; a deeper pyramid starts from fewer, coarser blocks.
CorrelativeMatch SearchBranchAndBound(const FieldPyramid& pyramid, const std::vector<Eigen::Vector2d>& points,
                                      const frontend::Pose2& initial, const GlobalSearchOptions& options);

}  // namespace contextslam::backend
