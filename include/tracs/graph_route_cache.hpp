// A* on the directed routing graph (vertices = junctions, w(e) = length, Manhattan heuristic
// between junctions) with the route cache of the TRACS paper (sec. II-B), keyed by the
// ordered (entry, exit) junction pair. A hit returns exactly what a fresh search returns (the
// search is deterministic: equal-f ties go to the last pushed), so a cache shared by many
// threads cannot change any route.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "tracs/bucket_queue.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs {

struct GraphRoute {
  int cost = -1;                    // moves; -1 when `to` is unreachable
  std::vector<std::int32_t> edges;  // edge ids in travel order
};

// Per-thread scratch for graph_astar (sized to the junction count, reused between calls).
struct GraphSearchScratch {
  std::vector<std::int32_t> g;
  std::vector<std::int32_t> parent_edge;
  std::vector<std::int32_t> parent;   // junction the parent edge leaves
  std::vector<std::uint32_t> stamp;   // g and parent are set in this generation
  std::vector<std::uint32_t> closed;  // expanded in this generation
  std::uint32_t generation = 0;
  BucketQueue open;
};

// The routing graph as flat arrays over junction indices: the search's inner loop reads
// these instead of walking RoutingEdge objects and dividing cells into coordinates.
struct JunctionArcs {
  explicit JunctionArcs(const RoutingGraph& graph);
  std::vector<Point> at;             // each junction's coordinates
  std::vector<std::int32_t> begin;   // the arcs of junction j are [begin[j], begin[j + 1])
  std::vector<std::int32_t> to;      // per arc: the junction it reaches,
  std::vector<std::int32_t> length;  // its moves,
  std::vector<std::int32_t> edge;    // and its edge id
};

// Shortest route between junction cells `from` and `to`; `expansions` counts popped nodes.
GraphRoute graph_astar(const RoutingGraph& graph, const JunctionArcs& arcs, Cell from, Cell to,
                       GraphSearchScratch& scratch, std::uint64_t& expansions);
// The same, building the arcs for this one search.
GraphRoute graph_astar(const RoutingGraph& graph, Cell from, Cell to, GraphSearchScratch& scratch,
                       std::uint64_t& expansions);

class GraphRouteCache {
 public:
  explicit GraphRouteCache(const RoutingGraph& graph) : graph_(graph), arcs_(graph) {}
  // The route from junction cell `from` to junction cell `to`, from the cache or from A*.
  GraphRoute get(Cell from, Cell to, GraphSearchScratch& scratch, std::uint64_t& expansions, bool& hit);
  std::size_t size() const;

 private:
  static constexpr std::size_t kShards = 64;
  struct Shard {
    mutable std::mutex mutex;
    std::unordered_map<std::uint64_t, GraphRoute> routes;
  };
  const RoutingGraph& graph_;
  JunctionArcs arcs_;
  std::array<Shard, kShards> shards_;
};

}  // namespace tracs
