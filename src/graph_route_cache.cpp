#include "tracs/graph_route_cache.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <queue>
#include <tuple>

namespace tracs {

namespace {

int manhattan(const Grid& grid, Cell a, Cell b) {
  const Point pa = grid.point(a);
  const Point pb = grid.point(b);
  return std::abs(pa.x - pb.x) + std::abs(pa.y - pb.y);
}

}  // namespace

GraphRoute graph_astar(const RoutingGraph& graph, Cell from, Cell to, GraphSearchScratch& s,
                       std::uint64_t& expansions) {
  const std::size_t n = graph.junctions().size();
  if (s.stamp.size() != n) {
    s.g.assign(n, 0);
    s.parent_edge.assign(n, -1);
    s.stamp.assign(n, 0);
    s.generation = 0;
  }
  if (++s.generation == 0) {  // wrapped: forget every old stamp
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.generation = 1;
  }
  const Grid& grid = graph.grid();
  const std::int32_t src = graph.junction_index(from);
  const std::int32_t dst = graph.junction_index(to);
  // (f, g, junction): lowest f first; ties by lower g, then lower junction index.
  using Entry = std::tuple<int, int, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  s.stamp[src] = s.generation;
  s.g[src] = 0;
  s.parent_edge[src] = -1;
  open.emplace(manhattan(grid, from, to), 0, src);
  GraphRoute out;
  while (!open.empty()) {
    const auto [f, gv, j] = open.top();
    open.pop();
    if (gv != s.g[j]) continue;  // superseded
    ++expansions;
    if (j == dst) {
      out.cost = gv;
      for (std::int32_t e = s.parent_edge[j]; e >= 0;
           e = s.parent_edge[graph.junction_index(graph.edges()[e].from)]) {
        out.edges.push_back(e);
      }
      std::reverse(out.edges.begin(), out.edges.end());
      return out;
    }
    for (std::int32_t id : graph.out_edges(graph.junctions()[j])) {
      const RoutingEdge& e = graph.edges()[id];
      const std::int32_t t = graph.junction_index(e.to);
      const int ng = gv + e.length();
      if (s.stamp[t] != s.generation || ng < s.g[t]) {
        s.stamp[t] = s.generation;
        s.g[t] = ng;
        s.parent_edge[t] = id;
        open.emplace(ng + manhattan(grid, e.to, to), ng, t);
      }
    }
  }
  return out;
}

GraphRoute GraphRouteCache::get(Cell from, Cell to, GraphSearchScratch& scratch, std::uint64_t& expansions,
                                bool& hit) {
  const std::uint64_t key =
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) | static_cast<std::uint32_t>(to);
  Shard& shard = shards_[std::hash<std::uint64_t>{}(key * 0x9E3779B97F4A7C15ULL >> 7) % kShards];
  {
    std::lock_guard<std::mutex> lock(shard.mutex);
    const auto it = shard.routes.find(key);
    if (it != shard.routes.end()) {
      hit = true;
      return it->second;
    }
  }
  hit = false;
  GraphRoute route = graph_astar(graph_, from, to, scratch, expansions);
  std::lock_guard<std::mutex> lock(shard.mutex);
  shard.routes.emplace(key, route);  // a racing thread computed the same route: keep either
  return route;
}

std::size_t GraphRouteCache::size() const {
  std::size_t total = 0;
  for (const Shard& s : shards_) {
    std::lock_guard<std::mutex> lock(s.mutex);
    total += s.routes.size();
  }
  return total;
}

}  // namespace tracs
