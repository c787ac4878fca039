#include "tracs/grid_search.hpp"

#include <algorithm>

namespace tracs {

std::vector<std::int32_t> bfs_distances(const Grid& grid, Cell source) {
  std::vector<std::int32_t> dist(grid.size(), kUnreachable);
  if (!grid.is_free(source)) return dist;
  std::vector<Cell> queue;
  queue.reserve(grid.free_count());
  queue.push_back(source);
  dist[source] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    for (Move m : kMoves) {
      const Cell n = grid.step(c, m);
      if (n != kNoCell && dist[n] == kUnreachable) {
        dist[n] = dist[c] + 1;
        queue.push_back(n);
      }
    }
  }
  return dist;
}

std::int32_t Components::largest() const {
  if (size.empty()) return -1;
  return static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
}

Components connected_components(const Grid& grid) {
  Components out;
  out.label.assign(grid.size(), -1);
  std::vector<Cell> stack;
  for (Cell s = 0; s < static_cast<Cell>(grid.size()); ++s) {
    if (!grid.is_free(s) || out.label[s] >= 0) continue;
    const auto id = static_cast<std::int32_t>(out.size.size());
    out.size.push_back(0);
    out.label[s] = id;
    stack.push_back(s);
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      ++out.size[id];
      for (Move m : kMoves) {
        const Cell n = grid.step(c, m);
        if (n != kNoCell && out.label[n] < 0) {
          out.label[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  return out;
}

}  // namespace tracs
