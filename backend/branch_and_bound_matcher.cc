#include "backend/branch_and_bound_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>

namespace contextslam::backend {
namespace {

// A block of 2^level × 2^level translations from (x, y) up, in cells from the initial
// translation, at one rotation; 'score' bounds those of every translation in it (level 0: is it).
struct Candidate {
  int rotation = 0;
  int x = 0;
  int y = 0;
  double score = 0.0;
};

// Better first; ties to the first rotation, then the lowest translation (y, then x): the order
// an exhaustive search visiting rotation by rotation, row by row would keep.
bool Before(const Candidate& a, const Candidate& b) {
  if (a.score != b.score) return a.score > b.score;
  if (a.rotation != b.rotation) return a.rotation < b.rotation;
  if (a.y != b.y) return a.y < b.y;
  return a.x < b.x;
}

class Search {
 public:
  Search(const FieldPyramid& pyramid, const std::vector<Eigen::Vector2d>& points, const frontend::Pose2& initial,
         const GlobalSearchOptions& options)
      : pyramid_(pyramid), points_(points), initial_(initial), options_(options) {
    const LikelihoodField& field = pyramid.level(0);
    resolution_ = field.resolution();
    double farthest = 0.0;
    for (const Eigen::Vector2d& p : points) farthest = std::max(farthest, p.norm());
    step_rad_ = options.angular_step_rad;
    if (step_rad_ <= 0.0) {
      // The farthest point moves by one cell between two rotations (law of cosines).
      const double r = std::max(farthest, resolution_);
      step_rad_ = std::acos(std::clamp(1.0 - resolution_ * resolution_ / (2.0 * r * r), -1.0, 1.0));
    }
    angular_steps_ = static_cast<int>(std::floor(options.window_rad / step_rad_ + 1e-9));
    window_cells_ = static_cast<int>(std::ceil(options.window_m / resolution_ - 1e-9));
    // Per rotation and level, each point's cell at the initial translation.
    const int rotations = 2 * angular_steps_ + 1;
    cells_.assign(static_cast<std::size_t>(rotations) * (pyramid.depth() + 1), {});
    const Eigen::Vector2d t0(initial.x_m, initial.y_m);
    for (int r = 0; r < rotations; ++r) {
      const Eigen::Rotation2Dd rotation(Theta(r));
      std::vector<Eigen::Vector2d> turned(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) turned[i] = rotation * points[i] + t0;
      for (int h = 0; h <= pyramid.depth(); ++h) {
        std::vector<Eigen::Vector2i>& cells = Cells(r, h);
        cells.reserve(points.size());
        for (const Eigen::Vector2d& p : turned) cells.push_back(pyramid.level(h).CellOf(p));
      }
    }
  }

  CorrelativeMatch Run() {
    CorrelativeMatch best;
    if (points_.empty() || pyramid_.level(0).empty()) return best;
    const int top = pyramid_.depth();
    const int size = 1 << top;
    std::vector<Candidate> candidates;
    for (int r = 0; r < 2 * angular_steps_ + 1; ++r) {
      for (int y = -window_cells_; y <= window_cells_; y += size) {
        for (int x = -window_cells_; x <= window_cells_; x += size) candidates.push_back(Scored({r, x, y}, top));
      }
    }
    std::sort(candidates.begin(), candidates.end(), Before);
    best_ = {0, 0, 0, options_.min_score};
    found_ = false;
    Branch(candidates, top);
    if (!found_) return best;
    best.ok = true;
    best.score = best_.score;
    best.pose = frontend::Pose2(initial_.x_m + best_.x * resolution_, initial_.y_m + best_.y * resolution_,
                                Theta(best_.rotation));
    return best;
  }

 private:
  double Theta(int rotation) const { return initial_.theta_rad + (rotation - angular_steps_) * step_rad_; }

  std::vector<Eigen::Vector2i>& Cells(int rotation, int level) {
    return cells_[static_cast<std::size_t>(rotation) * (pyramid_.depth() + 1) + level];
  }

  // The mean over all points of the level's value at their cells shifted by the block's offset,
  // unknown cells counting 0: at level h a bound on the block's translations.
  Candidate Scored(Candidate c, int level) {
    const LikelihoodField& field = pyramid_.level(level);
    double sum = 0.0;
    for (const Eigen::Vector2i& cell : Cells(c.rotation, level)) {
      sum += std::max(0.0f, field.ValueOfCell(cell.x() + c.x, cell.y() + c.y));
    }
    c.score = sum / static_cast<double>(points_.size());
    return c;
  }

  // Depth first, the best block first: its leaves raise the bar the others must beat.
  void Branch(const std::vector<Candidate>& candidates, int level) {
    for (const Candidate& c : candidates) {
      // Sorted: nothing after a block bounded below the best can beat it. A block bounded at
      // the best may still hold an equal candidate that comes first; the bar min_score itself
      // must be beaten.
      if (c.score < best_.score || (c.score == best_.score && !found_)) break;
      if (level == 0) {
        if (!found_ || Before(c, best_)) {
          best_ = c;
          found_ = true;
        }
        continue;
      }
      const int half = 1 << (level - 1);
      std::vector<Candidate> children;
      for (int dy : {0, half}) {
        for (int dx : {0, half}) {
          const Candidate child{c.rotation, c.x + dx, c.y + dy, 0.0};
          if (child.x > window_cells_ || child.y > window_cells_) continue;
          children.push_back(Scored(child, level - 1));
        }
      }
      std::sort(children.begin(), children.end(), Before);
      Branch(children, level - 1);
    }
  }

  const FieldPyramid& pyramid_;
  const std::vector<Eigen::Vector2d>& points_;
  frontend::Pose2 initial_;
  GlobalSearchOptions options_;
  double resolution_ = 0.05;
  double step_rad_ = 0.01;
  int angular_steps_ = 0;
  int window_cells_ = 0;
  std::vector<std::vector<Eigen::Vector2i>> cells_;
  Candidate best_;
  bool found_ = false;
};

}  // namespace

FieldPyramid::FieldPyramid(const LikelihoodField& field, int depth) {
  levels_.push_back(field);
  for (int h = 1; h <= std::max(0, depth); ++h) levels_.push_back(levels_.back().MaxPooledDoubled(1 << (h - 1)));
}

CorrelativeMatch SearchBranchAndBound(const FieldPyramid& pyramid, const std::vector<Eigen::Vector2d>& points,
                                      const frontend::Pose2& initial, const GlobalSearchOptions& options) {
  return Search(pyramid, points, initial, options).Run();
}

std::string GlobalSearchOptions::Validate() const {
  if (!(window_m >= 0.0 && window_m < 1e4)) return "window_m must be in [0, 1e4)";
  if (!(window_rad >= 0.0 && window_rad <= M_PI)) return "window_rad must be in [0, pi]";
  if (!(angular_step_rad >= 0.0)) return "angular_step_rad must not be negative";
  if (!(min_score >= 0.0 && min_score < 1.0)) return "min_score must be in [0, 1)";
  return "";
}

}  // namespace contextslam::backend
