#include "frontend/legs/scan_clusters.h"

#include <algorithm>
#include <cmath>

namespace contextslam::frontend::legs {
namespace {

// Whether point 'p' of the beam with unit direction 'direction' continues the line through 'a'
// then 'b' (the two previous points of the cluster).
bool ContinuesLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
                   const Eigen::Vector2d& direction, const ClusterOptions& options) {
  const Eigen::Vector2d along = b - a;
  // b + s·along = t·direction  ->  t from the 2x2 system.
  const double det = along.x() * direction.y() - along.y() * direction.x();
  if (std::abs(det) < 1e-12) return false;
  const double t = (along.x() * b.y() - along.y() * b.x()) / det;
  if (t <= 0.0) return false;
  const double tolerance = options.continuation_tolerance_m + options.continuation_ratio * along.norm();
  return std::abs(p.norm() - t) <= tolerance;
}

}  // namespace

Eigen::Vector2d ScanCluster::Centroid() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points_m) sum += p;
  return points_m.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(points_m.size()));
}

Eigen::Vector2d BeamPoint(const LaserScan& scan, std::size_t i) {
  const double angle = scan.BeamAngle(i);
  return static_cast<double>(scan.ranges_m[i]) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

std::vector<ScanCluster> ClusterScan(const LaserScan& scan, const ClusterOptions& options) {
  std::vector<ScanCluster> clusters;
  ScanCluster current;
  auto close = [&]() {
    if (current.size() >= std::max<std::size_t>(options.min_beams, 1)) clusters.push_back(std::move(current));
    current = ScanCluster();
  };
  const double increment = std::abs(scan.angle_increment_rad);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i) || scan.IsNoReturn(i) || !std::isfinite(scan.ranges_m[i])) {
      close();
      continue;
    }
    const Eigen::Vector2d p = BeamPoint(scan, i);
    if (!current.points_m.empty()) {
      const Eigen::Vector2d& previous = current.points_m.back();
      const double gap = (p - previous).norm();
      const double allowed = std::max(options.min_gap_m, options.gap_beams * previous.norm() * increment);
      bool joins = gap <= allowed;
      if (!joins && current.size() >= 2) {
        joins = ContinuesLine(current.points_m[current.size() - 2], previous, p, p.normalized(), options);
      } else if (!joins && i + 1 < scan.size() && scan.IsValid(i + 1) && !scan.IsNoReturn(i + 1)) {
        // A run of one point has no line yet: the next point must continue the line through
        // the two (a grazing wall's far end, where its points lie farthest apart).
        const Eigen::Vector2d next = BeamPoint(scan, i + 1);
        joins = ContinuesLine(previous, p, next, next.normalized(), options);
      }
      if (!joins) close();
    }
    if (current.points_m.empty()) current.first_beam = i;
    current.last_beam = i;
    current.points_m.push_back(p);
  }
  close();
  return clusters;
}

}  // namespace contextslam::frontend::legs
