#include "frontend/odometry_track.h"

#include <algorithm>
#include <cassert>

namespace contextslam::frontend {

OdometryTrack::OdometryTrack(std::vector<Odometry> readings) : readings_(std::move(readings)) {
  assert(!readings_.empty());
  std::stable_sort(readings_.begin(), readings_.end(),
                   [](const Odometry& a, const Odometry& b) { return a.timestamp_s < b.timestamp_s; });
}

Odometry OdometryTrack::At(double time_s) const {
  const auto after = std::lower_bound(readings_.begin(), readings_.end(), time_s,
                                      [](const Odometry& o, double t) { return o.timestamp_s < t; });
  if (after != readings_.end() && after->timestamp_s == time_s) return *after;
  if (after == readings_.begin()) return readings_.front();
  if (after == readings_.end()) return readings_.back();
  const Odometry& a = *(after - 1);
  const Odometry& b = *after;
  Odometry odometry = a;
  odometry.timestamp_s = time_s;
  odometry.pose = Interpolate(a.pose, b.pose, (time_s - a.timestamp_s) / (b.timestamp_s - a.timestamp_s));
  return odometry;
}

}  // namespace contextslam::frontend
