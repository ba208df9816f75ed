#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace contextslam::frontend {

// Reorders 'items' in place so that items[i] becomes the old items[order[i]], following the
// permutation's cycles: no second copy of a log's messages is needed.
template <typename T>
void ApplyPermutation(const std::vector<std::size_t>& order, std::vector<T>& items) {
  std::vector<bool> placed(order.size(), false);
  for (std::size_t start = 0; start < order.size(); ++start) {
    if (placed[start] || order[start] == start) continue;
    T carried = std::move(items[start]);
    std::size_t i = start;
    while (order[i] != start) {
      items[i] = std::move(items[order[i]]);
      placed[i] = true;
      i = order[i];
    }
    items[i] = std::move(carried);
    placed[i] = true;
  }
}

}  // namespace contextslam::frontend
