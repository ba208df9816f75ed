#pragma once

#include <vector>

#include <Eigen/Core>

namespace contextslam::mapping {

// How a scan's surfaces face, in its own frame: the mean of n nᵀ over the unit normals n of its
// end points (each from the two beams beside it, when both end within 'max_gap_m'), a 2×2
// matrix of trace 1. A room's walls face every way (eigenvalues near ½, ½); a corridor's face
// across it only (near 1, 0): a match of that scan fixes nothing along the corridor. With fewer
// than 'min_normals' normals, ½ I: nothing is known of the surfaces.
Eigen::Matrix2d SurfaceNormalSpread(const std::vector<Eigen::Vector2d>& end_points, double max_gap_m = 0.3,
                                    int min_normals = 10);

// The share of a scan match's translational information left in each direction: the spread's
// eigenvalues doubled (a room: 1 both ways), clamped to ['floor', 1], on the same eigenvectors.
// A floor of 1 leaves the information whole in every direction.
Eigen::Matrix2d MatchInformationShare(const Eigen::Matrix2d& spread, double floor);

}  // namespace contextslam::mapping
