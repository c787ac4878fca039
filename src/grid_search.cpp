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

GridDistance::GridDistance(const Grid& grid) : grid_(&grid), g_(grid.size(), 0), seen_(grid.size(), 0) {}

std::int32_t GridDistance::operator()(Cell a, Cell b) {
  const Grid& grid = *grid_;
  if (!grid.is_free(a) || !grid.is_free(b)) return kUnreachable;
  if (a == b) return 0;
  if (++stamp_ == 0) {  // wrapped: old stamps could collide
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
  const Point pb = grid.point(b);
  auto h = [&](Cell c) { return manhattan(grid.point(c), pb); };
  // Lowest f first; on ties the larger g (the search runs straight at the goal instead of
  // filling the whole rectangle of equally short paths). Lazy deletion of stale entries.
  auto later = [](const Entry& x, const Entry& y) { return x.f != y.f ? x.f > y.f : x.g < y.g; };
  heap_.clear();
  auto push = [&](Cell c, std::int32_t g) {
    heap_.push_back({g + h(c), g, c});
    std::push_heap(heap_.begin(), heap_.end(), later);
  };
  seen_[a] = stamp_;
  g_[a] = 0;
  push(a, 0);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Entry top = heap_.back();
    heap_.pop_back();
    const Cell c = top.cell;
    if (top.g != g_[c]) continue;  // stale
    if (c == b) return g_[c];
    for (Move m : kMoves) {
      const Cell n = grid.step(c, m);
      if (n == kNoCell) continue;
      const std::int32_t g = g_[c] + 1;
      if (seen_[n] == stamp_ && g_[n] <= g) continue;
      seen_[n] = stamp_;
      g_[n] = g;
      push(n, g);
    }
  }
  return kUnreachable;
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
