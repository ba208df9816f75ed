#include "backend/graph_travel.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace contextslam::backend {

std::vector<double> TravelAlongGraph(const std::vector<double>& travel,
                                     const std::vector<std::vector<std::size_t>>& links, std::size_t k) {
  std::vector<double> distance(k + 1, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;  // (distance, keyframe), nearest first (Dijkstra)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  distance[k] = 0.0;
  open.push({0.0, k});
  while (!open.empty()) {
    const auto [d, i] = open.top();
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
    if (i < links.size()) {
      for (std::size_t j : links[i]) relax(j, 0.0);
    }
  }
  return distance;
}

}  // namespace contextslam::backend
