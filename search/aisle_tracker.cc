#include <cmath>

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

}  // namespace

const std::vector<Aisle>& AisleTracker::Update(const GridRaster& raster,
                                               const std::vector<mapping::ContextLandmark>& landmarks) {
  aisles_ = DetectAisles(raster, landmarks, options_);
  std::vector<bool> taken(seen_.size(), false);
  for (Aisle& aisle : aisles_) {
    int best = -1;
    double best_overlap = 0.0;
    for (std::size_t i = 0; i < seen_.size(); ++i) {
      const double overlap = taken[i] ? -1.0 : Overlap(seen_[i], aisle);
      if (overlap > best_overlap) best = static_cast<int>(i), best_overlap = overlap;
    }
    if (best >= 0) {
      taken[best] = true;
      aisle.id = seen_[best].id;
      seen_[best] = aisle;
    } else {
      aisle.id = next_id_++;
      seen_.push_back(aisle);
      taken.push_back(true);
    }
  }
  return aisles_;
}

}  // namespace contextslam::search
