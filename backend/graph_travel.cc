#include "backend/graph_travel.h"

#include <functional>
#include <limits>
#include <queue>

namespace contextslam::backend {

LoopTies::LoopTies(const std::vector<std::pair<std::size_t, std::size_t>>& submap_keyframes, std::size_t keyframes)
    : submap_keyframes_(submap_keyframes),
      submaps_of_(keyframes),
      closed_to_(keyframes),
      closers_(submap_keyframes.size()) {
  for (std::size_t s = 0; s < submap_keyframes.size(); ++s) {
    for (std::size_t j = submap_keyframes[s].first; j <= submap_keyframes[s].second && j < keyframes; ++j) {
      submaps_of_[j].push_back(s);
    }
  }
}

void LoopTies::AddClosure(std::size_t keyframe, std::size_t submap) {
  closed_to_[keyframe].push_back(submap);
  closers_[submap].push_back(keyframe);
}

std::vector<double> LoopTies::TravelFrom(const std::vector<double>& travel, std::size_t k) const {
  constexpr double kFar = std::numeric_limits<double>::infinity();
  std::vector<double> distance(k + 1, kFar);
  std::vector<char> expanded(submap_keyframes_.size(), 0);
  using Item = std::pair<double, std::size_t>;  // (distance, keyframe), nearest first (Dijkstra)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  distance[k] = 0.0;
  open.push({0.0, k});
  // A submap with a closer at or before k ties its keyframes and closers together.
  auto tied = [&](std::size_t s) {
    for (std::size_t c : closers_[s]) {
      if (c <= k) return true;
    }
    return false;
  };
  while (!open.empty()) {
    // Not a structured binding: lambdas capture those only from C++20 on.
    const double d = open.top().first;
    const std::size_t i = open.top().second;
    open.pop();
    if (d > distance[i]) continue;
    auto relax = [&](std::size_t j, double length) {
      if (j <= k && d + length < distance[j]) {
        distance[j] = d + length;
        open.push({distance[j], j});
      }
    };
    if (i > 0) relax(i - 1, travel[i] - travel[i - 1]);
    if (i < k) relax(i + 1, travel[i + 1] - travel[i]);
    auto expand = [&](std::size_t s) {
      if (expanded[s] || !tied(s)) return;
      expanded[s] = 1;  // first reached at the least distance: every tie of s gets it now
      for (std::size_t j = submap_keyframes_[s].first; j <= submap_keyframes_[s].second; ++j) relax(j, 0.0);
      for (std::size_t c : closers_[s]) relax(c, 0.0);
    };
    for (std::size_t s : submaps_of_[i]) expand(s);
    for (std::size_t s : closed_to_[i]) expand(s);
  }
  return distance;
}

}  // namespace contextslam::backend
