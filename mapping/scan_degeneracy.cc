#include "mapping/scan_degeneracy.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

namespace contextslam::mapping {

Eigen::Matrix2d SurfaceNormalSpread(const std::vector<Eigen::Vector2d>& end_points, double max_gap_m, int min_normals) {
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  int count = 0;
  for (std::size_t i = 1; i + 1 < end_points.size(); ++i) {
    const Eigen::Vector2d before = end_points[i] - end_points[i - 1];
    const Eigen::Vector2d after = end_points[i + 1] - end_points[i];
    if (before.norm() > max_gap_m || after.norm() > max_gap_m) continue;  // an edge or a gap
    const Eigen::Vector2d tangent = end_points[i + 1] - end_points[i - 1];
    const double length = tangent.norm();
    if (length <= 0.0) continue;
    const Eigen::Vector2d normal(-tangent.y() / length, tangent.x() / length);
    sum += normal * normal.transpose();
    ++count;
  }
  if (count < std::max(1, min_normals)) return 0.5 * Eigen::Matrix2d::Identity();
  return sum / count;
}

Eigen::Matrix2d MatchInformationShare(const Eigen::Matrix2d& spread, double floor) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread);
  const Eigen::Vector2d share = (2.0 * eigen.eigenvalues()).cwiseMax(floor).cwiseMin(1.0);
  return eigen.eigenvectors() * share.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace contextslam::mapping
