#pragma once

#include <cstddef>
#include <vector>

namespace contextslam::backend {

// Per keyframe 0 … k, the shortest path from keyframe k through the graph: consecutive
// keyframes are 'travel[i + 1] − travel[i]' apart ('travel' the path length at each keyframe),
// and 'links[i]' lists the keyframes a loop closure ties keyframe i to, at no length. How far
// the estimate may have drifted between k and each earlier keyframe: a robot that keeps
// returning to places it closed loops in is never far along the graph from them, however long
// its path. Keyframes after k are not passed through.
std::vector<double> TravelAlongGraph(const std::vector<double>& travel,
                                     const std::vector<std::vector<std::size_t>>& links, std::size_t k);

}  // namespace contextslam::backend
