#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace contextslam::backend {

// The scan closures found so far, as ties between keyframes and submaps: a closure of keyframe
// k with submap s puts k at no distance from every keyframe of s (and from every other keyframe
// that closed a loop with s).
class LoopTies {
 public:
  // 'submap_keyframes': the first and last keyframe of each submap; 'keyframes': their count.
  LoopTies(const std::vector<std::pair<std::size_t, std::size_t>>& submap_keyframes, std::size_t keyframes);

  void AddClosure(std::size_t keyframe, std::size_t submap);

  // Per keyframe 0 … k, the shortest path from keyframe k through the graph: consecutive
  // keyframes are 'travel[i + 1] − travel[i]' apart ('travel' the path length at each
  // keyframe), tied ones are at no distance. How far the estimate may have drifted between k
  // and each earlier keyframe: a robot that keeps returning to places it closed loops in is
  // never far along the graph from them, however long its path. Keyframes after k are not
  // passed through. Each submap is expanded once, so the cost grows with the keyframes and
  // closures, not with their product.
  std::vector<double> TravelFrom(const std::vector<double>& travel, std::size_t k) const;

 private:
  std::vector<std::pair<std::size_t, std::size_t>> submap_keyframes_;
  std::vector<std::vector<std::size_t>> submaps_of_;  // per keyframe: the submaps it lies in
  std::vector<std::vector<std::size_t>> closed_to_;   // per keyframe: the submaps it closed a loop with
  std::vector<std::vector<std::size_t>> closers_;     // per submap: the keyframes that closed a loop with it
};

}  // namespace contextslam::backend
