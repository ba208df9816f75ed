#include "backend/correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <Eigen/Geometry>

namespace contextslam::backend {

namespace {

// Adds 'n' cells of a field row, 'step' apart from 'row' on, to 'sum' and counts the known ones
// in 'count'. An unknown cell is negative, its sign bit set: masking its bits with that bit makes
// it add +0.0, and without a branch the compiler vectorises the loop (the default lattice step
// of one cell written out, restrict: the pointers never overlap).
inline std::uint32_t Bits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
inline std::uint32_t UnknownBit(float value) { return Bits(value) >> 31; }
inline float KnownOrZero(float value) {
  const std::uint32_t bits = Bits(value) & (UnknownBit(value) - 1u);
  float known;
  std::memcpy(&known, &bits, sizeof known);
  return known;
}

void AddRow(const float* __restrict row, int step, int n, double* __restrict sum, int* __restrict count) {
  if (step == 1) {
    for (int i = 0; i < n; ++i) {
      sum[i] += KnownOrZero(row[i]);
      count[i] += static_cast<int>(1u - UnknownBit(row[i]));
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    sum[i] += KnownOrZero(row[i * step]);
    count[i] += static_cast<int>(1u - UnknownBit(row[i * step]));
  }
}

// Scores every candidate of the window and hands each with enough known beams to 'visit'
// (pose, score), in a fixed order: rotation by rotation, then translation row by row.
template <typename Visit>
void ScoreWindow(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                 const frontend::Pose2& initial, const CorrelativeSearchOptions& options, Visit&& visit) {
  if (points.empty() || field.empty()) return;
  // The translation lattice in whole cells of the field: a shift by k cells moves every point's
  // cell by k, so each rotation's cells are computed once and each translation only adds.
  const int step_cells = std::max(1, static_cast<int>(std::lround(options.linear_step_m / field.resolution())));
  const double step_m = step_cells * field.resolution();
  const int linear_steps = static_cast<int>(std::floor(options.window_m / step_m + 1e-9));
  const int angular_steps = static_cast<int>(std::floor(options.window_rad / options.angular_step_rad + 1e-9));
  const std::size_t min_known = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(options.min_known_fraction * static_cast<double>(points.size()))));
  const Eigen::Vector2d t0(initial.x_m, initial.y_m);
  const int side = 2 * linear_steps + 1;
  const int reach = linear_steps * step_cells;  // cells from a point's cell to the lattice edge
  std::vector<Eigen::Vector2i> cells(points.size());
  // Per translation (row-major, iy then ix): the sum of the known cells' values and their count.
  std::vector<double> sums(static_cast<std::size_t>(side) * side);
  std::vector<int> known(sums.size());
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double theta = initial.theta_rad + a * options.angular_step_rad;
    const Eigen::Rotation2Dd rotation(theta);
    for (std::size_t i = 0; i < points.size(); ++i) cells[i] = field.CellOf(rotation * points[i] + t0);
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(known.begin(), known.end(), 0);
    // Point by point, each over all translations: the cells a point visits are a block of the
    // field read row by row, where candidate by candidate they would be scattered. Every
    // candidate still sums its points in their order, so the scores are the same to the bit.
    for (const Eigen::Vector2i& c : cells) {
      for (int iy = 0; iy < side; ++iy) {
        const int y = c.y() - reach + iy * step_cells;
        double* sum = sums.data() + static_cast<std::size_t>(iy) * side;
        int* count = known.data() + static_cast<std::size_t>(iy) * side;
        if (const float* row = field.RowSpan(c.x() - reach, c.x() + reach, y)) {
          AddRow(row, step_cells, side, sum, count);
        } else {
          for (int ix = 0; ix < side; ++ix) {
            const float value = field.ValueOfCell(c.x() - reach + ix * step_cells, y);
            sum[ix] += std::max(value, 0.0f);
            count[ix] += value >= 0.0f;
          }
        }
      }
    }
    for (int iy = -linear_steps; iy <= linear_steps; ++iy) {
      for (int ix = -linear_steps; ix <= linear_steps; ++ix) {
        const std::size_t j = static_cast<std::size_t>(iy + linear_steps) * side + (ix + linear_steps);
        if (static_cast<std::size_t>(known[j]) < min_known) continue;
        visit(frontend::Pose2(t0.x() + ix * step_m, t0.y() + iy * step_m, theta),
              sums[j] / static_cast<double>(known[j]));
      }
    }
  }
}

}  // namespace

CorrelativeMatch SearchCorrelative(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                                   const frontend::Pose2& initial, const CorrelativeSearchOptions& options) {
  CorrelativeMatch best;
  ScoreWindow(field, points, initial, options, [&](const frontend::Pose2& pose, double score) {
    if (!best.ok || score > best.score) best = {pose, score, true};
  });
  return best;
}

std::vector<CorrelativeMatch> SearchCorrelativeBest(const LikelihoodField& field,
                                                    const std::vector<Eigen::Vector2d>& points,
                                                    const frontend::Pose2& initial,
                                                    const CorrelativeSearchOptions& options, std::size_t count) {
  std::vector<CorrelativeMatch> best;
  ScoreWindow(field, points, initial, options, [&](const frontend::Pose2& pose, double score) {
    best.push_back({pose, score, true});
  });
  // Best first; among equal scores, the earlier candidate.
  std::stable_sort(best.begin(), best.end(),
                   [](const CorrelativeMatch& a, const CorrelativeMatch& b) { return a.score > b.score; });
  if (best.size() > count) best.resize(count);
  return best;
}

CorrelativeMatch SearchWide(const LikelihoodField& field, const LikelihoodField& pooled, int pooled_cells,
                            const std::vector<Eigen::Vector2d>& points, const frontend::Pose2& initial,
                            const CorrelativeSearchOptions& options, std::size_t candidates) {
  CorrelativeSearchOptions coarse = options;
  const int cells = std::max(1, pooled_cells);
  coarse.linear_step_m = cells * field.resolution();
  CorrelativeSearchOptions fine = options;
  fine.window_m = 0.5 * coarse.linear_step_m;
  fine.window_rad = 0.0;
  CorrelativeMatch best;
  for (const CorrelativeMatch& bound : SearchCorrelativeBest(pooled, points, initial, coarse, candidates)) {
    // A coarse candidate's score bounds those of the fine lattice in its block (from it up by
    // less than one coarse step): a block bounded below the best fine score holds nothing better.
    if (best.ok && bound.score <= best.score) break;
    const double half = fine.window_m;
    const frontend::Pose2 centre(bound.pose.x_m + half, bound.pose.y_m + half, bound.pose.theta_rad);
    const CorrelativeMatch match = SearchCorrelative(field, points, centre, fine);
    if (match.ok && (!best.ok || match.score > best.score)) best = match;
  }
  return best;
}

std::string CorrelativeSearchOptions::Validate() const {
  if (!(window_m >= 0.0)) return "window_m must not be negative";
  if (!(window_rad >= 0.0)) return "window_rad must not be negative";
  if (!(linear_step_m > 0.0)) return "linear_step_m must be positive";
  if (!(angular_step_rad > 0.0)) return "angular_step_rad must be positive";
  if (!(min_known_fraction > 0.0 && min_known_fraction <= 1.0)) return "min_known_fraction must be in (0, 1]";
  return "";
}

}  // namespace contextslam::backend
