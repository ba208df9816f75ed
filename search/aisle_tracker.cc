#include <algorithm>
#include <cmath>
#include <tuple>

#include "search/aisles.h"

namespace contextslam::search {
namespace {

// How far 'b' overlaps 'a' along a's centre line (metres), or a negative number when they are
// not the same corridor: not parallel, or more than half a width apart across.
double Overlap(const Aisle& a, const Aisle& b) {
  const Eigen::Vector2d along = a.entrance_b_m - a.entrance_a_m;
  const double length = along.norm();
  if (length <= 0.0) return -1.0;
  const Eigen::Vector2d d = along / length;
  const Eigen::Vector2d b_along = b.entrance_b_m - b.entrance_a_m;
  if (b_along.norm() <= 0.0 || std::abs(d.dot(b_along.normalized())) < std::cos(15.0 * M_PI / 180.0)) return -1.0;
  const Eigen::Vector2d middle = (b.entrance_a_m + b.entrance_b_m) / 2.0 - a.entrance_a_m;
  const double across = std::abs(middle.x() * d.y() - middle.y() * d.x());
  if (across > std::max(a.width_m, b.width_m) / 2.0) return -1.0;
  const double t0 = (b.entrance_a_m - a.entrance_a_m).dot(d), t1 = (b.entrance_b_m - a.entrance_a_m).dot(d);
  return std::min(std::max(t0, t1), length) - std::max(std::min(t0, t1), 0.0);
}

// 'detected' as remembered: its entrances stretched along its centre line over the extent
// 'before' was remembered with. A map that shows an aisle in pieces for a while (a patch not
// yet seen across it) then does not shrink the aisle's memory, and the whole aisle, seen again,
// overlaps it most.
Aisle Remembered(const Aisle& detected, const Aisle& before) {
  Aisle remembered = detected;
  const Eigen::Vector2d along = detected.entrance_b_m - detected.entrance_a_m;
  const double length = along.norm();
  if (length <= 0.0) return remembered;
  const Eigen::Vector2d d = along / length;
  const double t0 = (before.entrance_a_m - detected.entrance_a_m).dot(d);
  const double t1 = (before.entrance_b_m - detected.entrance_a_m).dot(d);
  remembered.entrance_a_m = detected.entrance_a_m + std::min({0.0, t0, t1}) * d;
  remembered.entrance_b_m = detected.entrance_a_m + std::max({length, t0, t1}) * d;
  return remembered;
}

}  // namespace

const std::vector<Aisle>& AisleTracker::Update(const GridRaster& raster,
                                               const std::vector<mapping::ContextLandmark>& landmarks) {
  aisles_ = DetectAisles(raster, landmarks, options_);
  // Largest overlaps first: when a map shows one aisle in two pieces, the larger keeps its id
  // whatever order the detection lists them in.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // overlap, aisle, seen
  for (std::size_t a = 0; a < aisles_.size(); ++a) {
    for (std::size_t s = 0; s < seen_.size(); ++s) {
      const double overlap = Overlap(seen_[s], aisles_[a]);
      if (overlap > 0.0) pairs.emplace_back(overlap, a, s);
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  std::vector<int> match(aisles_.size(), -1);
  std::vector<bool> taken(seen_.size(), false);
  for (const auto& [overlap, a, s] : pairs) {
    if (match[a] >= 0 || taken[s]) continue;
    match[a] = static_cast<int>(s);
    taken[s] = true;
  }
  for (std::size_t a = 0; a < aisles_.size(); ++a) {
    Aisle& aisle = aisles_[a];
    if (match[a] >= 0) {
      Aisle& before = seen_[static_cast<std::size_t>(match[a])];
      aisle.id = before.id;
      before = Remembered(aisle, before);
    } else {
      aisle.id = next_id_++;
      seen_.push_back(aisle);
    }
  }
  return aisles_;
}

}  // namespace contextslam::search
