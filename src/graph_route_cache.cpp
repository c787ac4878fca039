#include "tracs/graph_route_cache.hpp"

#include <algorithm>
#include <functional>

namespace tracs {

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
    s.closed.assign(n, 0);
    s.generation = 0;
  }
  if (++s.generation == 0) {  // wrapped: forget every old stamp
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    std::fill(s.closed.begin(), s.closed.end(), 0);
    s.generation = 1;
  }
  const std::int32_t src = graph.junction_index(from);
  const std::int32_t dst = graph.junction_index(to);
  const Point goal = arcs.at[static_cast<std::size_t>(dst)];
  s.stamp[src] = s.generation;
  s.g[src] = 0;
  s.parent_edge[src] = -1;
  const int h0 = manhattan(arcs.at[static_cast<std::size_t>(src)], goal);
  s.open.reset(h0);
  s.open.push(h0, src);
  GraphRoute out;
  while (!s.open.empty()) {
    const std::int32_t j = s.open.pop().item;
    if (s.closed[j] == s.generation) continue;  // superseded
    s.closed[j] = s.generation;
    const int gv = s.g[j];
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
        s.open.push(ng + manhattan(arcs.at[static_cast<std::size_t>(t)], goal), t);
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
