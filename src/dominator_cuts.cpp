// Cut cells from dominator trees (dominator_cuts.hpp).
#include "dominator_cuts.hpp"

#include <utility>

namespace tracs::staging_detail {
namespace {

// The reached cells in postorder of a depth-first search from the root; leaves not expanded.
std::vector<Cell> postorder(const RoutingGraph& graph, const std::vector<std::uint8_t>& free, Cell root,
                            bool forward, std::vector<std::int32_t>& post) {
  const Grid& grid = graph.grid();
  post.assign(grid.size(), -1);
  std::vector<Cell> by_post;
  std::vector<std::uint8_t> seen(grid.size(), 0);
  std::vector<std::pair<Cell, std::size_t>> stack{{root, 0}};
  seen[root] = 1;
  while (!stack.empty()) {
    auto& [u, k] = stack.back();
    if (k < kMoves.size() && free[u]) {
      const Move m = kMoves[k++];
      const Cell v = grid.step(u, m);
      if (v != kNoCell && !seen[v] && search_edge(graph, u, m, v, forward)) {
        seen[v] = 1;
        stack.emplace_back(v, 0);  // (u and k are not used after this)
      }
      continue;
    }
    post[u] = static_cast<std::int32_t>(by_post.size());
    by_post.push_back(u);
    stack.pop_back();
  }
  return by_post;
}

}  // namespace

std::vector<std::uint8_t> cutting_cells(const RoutingGraph& graph, const std::vector<std::uint8_t>& free,
                                        Cell root, const std::vector<std::uint8_t>& need, bool forward) {
  const Grid& grid = graph.grid();
  std::vector<std::int32_t> post;
  const std::vector<Cell> by_post = postorder(graph, free, root, forward, post);
  const auto n = static_cast<std::int32_t>(by_post.size());
  // idom by postorder number: the root is the highest, a dominator above what it dominates.
  std::vector<std::int32_t> idom(static_cast<std::size_t>(n), -1);
  const auto at = [&](std::int32_t x) -> std::int32_t& { return idom[static_cast<std::size_t>(x)]; };
  at(n - 1) = n - 1;
  const auto intersect = [&](std::int32_t a, std::int32_t b) {
    while (a != b) {
      while (a < b) a = at(a);
      while (b < a) b = at(b);
    }
    return a;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::int32_t x = n - 2; x >= 0; --x) {  // reverse postorder
      const Cell v = by_post[static_cast<std::size_t>(x)];
      std::int32_t best = -1;
      for (Move m : kMoves) {
        const Cell u = grid.step(v, opposite(m));  // u -> v is move m
        if (u == kNoCell || !free[u] || post[u] < 0 || !search_edge(graph, u, m, v, forward)) continue;
        if (at(post[u]) < 0) continue;  // not processed yet
        best = best < 0 ? post[u] : intersect(post[u], best);
      }
      if (best >= 0 && at(x) != best) {
        at(x) = best;
        changed = true;
      }
    }
  }
  // below[x]: needed cells strictly under x in the tree; children come before their parent.
  std::vector<std::int32_t> below(static_cast<std::size_t>(n), 0);
  std::vector<std::uint8_t> cut(grid.size(), kUnreached);
  for (std::int32_t x = 0; x < n; ++x) {
    const Cell v = by_post[static_cast<std::size_t>(x)];
    cut[v] = below[static_cast<std::size_t>(x)] > 0 ? kCuts : kCutsNothing;
    if (x < n - 1)
      below[static_cast<std::size_t>(at(x))] += below[static_cast<std::size_t>(x)] + (need[v] ? 1 : 0);
  }
  return cut;
}

}  // namespace tracs::staging_detail
