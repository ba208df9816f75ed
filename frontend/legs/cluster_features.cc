#include "frontend/legs/cluster_features.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace contextslam::frontend::legs {
namespace {

// Range seen by the nearest usable beam from 'beam' stepping by 'step', minus 'range': how far
// the scene behind the cluster's end lies (positive: the cluster stands in front).
double Jump(const LaserScan& scan, std::size_t beam, int step, double range) {
  const long n = static_cast<long>(scan.size());
  for (long i = static_cast<long>(beam) + step; i >= 0 && i < n; i += step) {
    if (!scan.IsValid(static_cast<std::size_t>(i))) continue;
    if (scan.IsNoReturn(static_cast<std::size_t>(i))) return kMaxJumpM;
    return std::clamp(static_cast<double>(scan.ranges_m[static_cast<std::size_t>(i)]) - range, -kMaxJumpM, kMaxJumpM);
  }
  return kMaxJumpM;
}

}  // namespace

const std::vector<std::string>& FeatureNames() {
  static const std::vector<std::string> names = {"points",      "width",    "length",         "linearity",
                                                 "circularity", "radius",   "mean_curvature", "boundary_regularity",
                                                 "spread",      "distance", "jump_before",    "jump_after"};
  return names;
}

CircleFit FitCircle(const std::vector<Eigen::Vector2d>& points) {
  CircleFit fit;
  const std::size_t n = points.size();
  if (n < 3) return fit;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  // x² + y² + D·x + E·y + F = 0 in coordinates about the mean (better conditioned).
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d q = points[i] - mean;
    a.row(static_cast<Eigen::Index>(i)) << q.x(), q.y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -q.squaredNorm();
  }
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d center(-0.5 * x(0), -0.5 * x(1));
  const double r2 = center.squaredNorm() - x(2);
  if (!std::isfinite(r2) || r2 <= 0.0 || r2 > kMaxRadiusM * kMaxRadiusM) {
    // Collinear: a circle of the cap's radius through the points says "straight".
    fit.center_m = mean;
    fit.radius_m = kMaxRadiusM;
    double sum = 0.0;
    for (const auto& p : points) sum += (p - mean).squaredNorm();
    fit.rms_m = std::sqrt(sum / static_cast<double>(n));
    return fit;
  }
  fit.center_m = center + mean;
  fit.radius_m = std::sqrt(r2);
  double sum = 0.0;
  for (const auto& p : points) {
    const double e = (p - fit.center_m).norm() - fit.radius_m;
    sum += e * e;
  }
  fit.rms_m = std::sqrt(sum / static_cast<double>(n));
  return fit;
}

ClusterFeatures ComputeFeatures(const LaserScan& scan, const ScanCluster& cluster) {
  ClusterFeatures f{};
  const std::vector<Eigen::Vector2d>& p = cluster.points_m;
  const std::size_t n = p.size();
  f[kPoints] = static_cast<float>(n);
  if (n == 0) return f;
  const Eigen::Vector2d centroid = cluster.Centroid();
  f[kWidth] = static_cast<float>((p.back() - p.front()).norm());

  double length = 0.0, step_sum = 0.0, step_sq = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    length += d;
    step_sum += d;
    step_sq += d * d;
  }
  f[kLength] = static_cast<float>(length);
  if (n > 1) {
    const double mean = step_sum / static_cast<double>(n - 1);
    f[kBoundaryRegularity] =
        static_cast<float>(std::sqrt(std::max(0.0, step_sq / static_cast<double>(n - 1) - mean * mean)));
  }

  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& q : p) scatter += (q - centroid) * (q - centroid).transpose();
  scatter /= static_cast<double>(n);
  // Smallest eigenvalue of the scatter: mean squared distance to the best line.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  f[kLinearity] = static_cast<float>(std::sqrt(std::max(0.0, eigen.eigenvalues()(0))));
  f[kSpread] = static_cast<float>(std::sqrt(std::max(0.0, scatter.trace())));

  const CircleFit circle = FitCircle(p);
  f[kCircularity] = static_cast<float>(circle.rms_m);
  f[kRadius] = static_cast<float>(circle.radius_m);

  // Menger curvature 4·area/(|ab|·|bc|·|ca|) of each triple, signed by whether the middle point
  // lies nearer the laser than its neighbours' chord (a leg's front bulges toward the laser).
  double curvature = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d ab = p[i] - p[i - 1], ac = p[i + 1] - p[i - 1];
    const double cross = ab.x() * ac.y() - ab.y() * ac.x();
    const double denominator = ab.norm() * (p[i + 1] - p[i]).norm() * ac.norm();
    if (denominator < 1e-12) continue;
    const double k = 2.0 * std::abs(cross) / denominator;
    const Eigen::Vector2d chord_mid = 0.5 * (p[i - 1] + p[i + 1]);
    curvature += p[i].norm() < chord_mid.norm() ? k : -k;
  }
  if (n > 2) f[kMeanCurvature] = static_cast<float>(curvature / static_cast<double>(n - 2));

  f[kDistance] = static_cast<float>(centroid.norm());
  f[kJumpBefore] = static_cast<float>(Jump(scan, cluster.first_beam, -1, p.front().norm()));
  f[kJumpAfter] = static_cast<float>(Jump(scan, cluster.last_beam, +1, p.back().norm()));
  return f;
}

}  // namespace contextslam::frontend::legs
