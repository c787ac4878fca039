#include "tracs/graph_route_cache.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <queue>

namespace tracs {

namespace {

// A search node's priority: lowest f first, ties by higher g (the deeper node: on the many
// equal-f nodes of a grid-like graph this walks one route instead of flooding the f-level),
// then lower junction index. f and the inverted g share one word, so most comparisons are one
// integer compare.
struct OpenEntry {
  std::uint64_t fg;
  std::int32_t j;
  friend bool operator>(const OpenEntry& a, const OpenEntry& b) {
    return a.fg != b.fg ? a.fg > b.fg : a.j > b.j;
  }
};

std::uint64_t pack(int f, int g) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(f)) << 32) | ~static_cast<std::uint32_t>(g);
}

int manhattan(Point a, Point b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

}  // namespace

JunctionArcs::JunctionArcs(const RoutingGraph& graph) {
  const std::vector<Cell>& js = graph.junctions();
  at.reserve(js.size());
  begin.reserve(js.size() + 1);
  begin.push_back(0);
  for (const Cell c : js) {
    at.push_back(graph.grid().point(c));
    for (const std::int32_t id : graph.out_edges(c)) {
      const RoutingEdge& e = graph.edges()[id];
      to.push_back(graph.junction_index(e.to));
      length.push_back(e.length());
      edge.push_back(id);
    }
    begin.push_back(static_cast<std::int32_t>(to.size()));
  }
}

GraphRoute graph_astar(const RoutingGraph& graph, Cell from, Cell to, GraphSearchScratch& s,
                       std::uint64_t& expansions) {
  return graph_astar(graph, JunctionArcs(graph), from, to, s, expansions);
}

GraphRoute graph_astar(const RoutingGraph& graph, const JunctionArcs& arcs, Cell from, Cell to,
                       GraphSearchScratch& s, std::uint64_t& expansions) {
  const std::size_t n = arcs.at.size();
  if (s.stamp.size() != n) {
    s.g.assign(n, 0);
    s.parent_edge.assign(n, -1);
    s.parent.assign(n, -1);
    s.stamp.assign(n, 0);
    s.generation = 0;
  }
  if (++s.generation == 0) {  // wrapped: forget every old stamp
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.generation = 1;
  }
  const std::int32_t src = graph.junction_index(from);
  const std::int32_t dst = graph.junction_index(to);
  const Point goal = arcs.at[static_cast<std::size_t>(dst)];
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  s.stamp[src] = s.generation;
  s.g[src] = 0;
  s.parent_edge[src] = -1;
  open.push({pack(manhattan(arcs.at[static_cast<std::size_t>(src)], goal), 0), src});
  GraphRoute out;
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    const std::int32_t j = top.j;
    const int gv = static_cast<int>(~static_cast<std::uint32_t>(top.fg));
    if (gv != s.g[j]) continue;  // superseded
    ++expansions;
    if (j == dst) {
      out.cost = gv;
      for (std::int32_t at = j; s.parent_edge[at] >= 0; at = s.parent[at])
        out.edges.push_back(s.parent_edge[at]);
      std::reverse(out.edges.begin(), out.edges.end());
      return out;
    }
    for (std::int32_t a = arcs.begin[j]; a < arcs.begin[j + 1]; ++a) {
      const std::int32_t t = arcs.to[a];
      const int ng = gv + arcs.length[a];
      if (s.stamp[t] != s.generation || ng < s.g[t]) {
        s.stamp[t] = s.generation;
        s.g[t] = ng;
        s.parent_edge[t] = arcs.edge[a];
        s.parent[t] = j;
        open.push({pack(ng + manhattan(arcs.at[static_cast<std::size_t>(t)], goal), ng), t});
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
  GraphRoute route = graph_astar(graph_, arcs_, from, to, scratch, expansions);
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
