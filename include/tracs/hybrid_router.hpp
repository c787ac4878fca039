// Hybrid spatial routing, stage II of the TRACS paper (Erande & Tiwari, sec. II-B,
// Algorithm 1): each robot's route is an entry leg on the grid, a route on the directed
// routing graph and an exit leg on the grid, the cheapest of the candidate compositions.
//
// Entry and exit points are junctions. A bounded search from the start over allowed moves
// collects the k nearest junctions it reaches (it does not expand past a junction: from there
// on the graph search is exact and cheaper); the search into the goal over reversed moves
// does the same. On a one-way lane that yields the lane's end, on a two-way lane both ends,
// so with k >= 2 (and two-way lanes whose ends lie within `radius` moves of every cell) the
// composition is a shortest route over the allowed moves. Graph legs come
// from a junction-to-junction table built once ("prepare") when it fits in
// `table_max_bytes`, otherwise from A* on the routing graph with a cache keyed by the ordered
// (entry, exit) junction pair. Every step of every route obeys RoutingGraph::allows().
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct RouterOptions {
  int k = 4;                                  // entry (and exit) candidates per robot
  int radius = 12;                            // moves the local searches go once they have found a junction
  int threads = 1;                            // route_all and the prepare step
  bool use_table = true;                      // build the junction table when it fits
  std::size_t table_max_bytes = 64ull << 20;  // memory cap of that table
};

struct RouterStats {
  std::uint64_t expansions = 0;     // nodes expanded by local and graph searches
  std::uint64_t cache_hits = 0;     // graph routes served by the (entry, exit) cache
  std::uint64_t cache_misses = 0;   // graph routes computed by A*
  std::uint64_t table_lookups = 0;  // graph routes served by the prepared table
};

class JunctionTable;
class GraphRouteCache;

class HybridRouter {
 public:
  HybridRouter(const RoutingGraph& graph, RouterOptions options);
  ~HybridRouter();
  HybridRouter(const HybridRouter&) = delete;
  HybridRouter& operator=(const HybridRouter&) = delete;

  // Cells from start to goal inclusive; every step obeys graph.allows(); empty if unreachable
  // (or if start or goal is blocked). route() and route_all() use the router's own workspace:
  // one call at a time per router (route_all parallelises inside).
  std::vector<Cell> route(Cell start, Cell goal);
  // All robots, in parallel on options.threads threads; identical for any thread count.
  // With `stop`, every worker checks its deadline before each robot and, once it has passed,
  // leaves the remaining routes empty (the caller sees stop->time_up() and gives up).
  std::vector<std::vector<Cell>> route_all(const std::vector<Cell>& starts, const std::vector<Cell>& goals,
                                           const Termination* stop = nullptr);

  RouterStats stats() const;
  void reset_stats();
  bool has_table() const { return table_ != nullptr; }
  double prepare_ms() const { return prepare_ms_; }  // time spent building the table
  const RouterOptions& options() const { return options_; }

  struct Workspace;  // per-thread scratch (local searches), defined in the .cpp

 private:
  std::vector<Cell> route_with(Workspace& ws, Cell start, Cell goal, RouterStats& local) const;

  void append_table_route(std::int32_t from, std::int32_t to, std::vector<Cell>& out) const;

  const RoutingGraph& graph_;
  RouterOptions options_;
  // The graph in flat arrays for the table walk: per junction index j and out-edge slot s
  // (at j * 4 + s, at most 4 moves leave a cell), the edge's end junction index and its cells.
  std::vector<std::int32_t> hop_to_;
  std::vector<std::int32_t> hop_cells_begin_;  // into hop_cells_, the interior then the end
  std::vector<Cell> hop_cells_;
  std::unique_ptr<JunctionTable> table_;
  std::unique_ptr<GraphRouteCache> cache_;
  std::unique_ptr<Workspace> own_;
  double prepare_ms_ = 0.0;
  std::atomic<std::uint64_t> expansions_{0}, hits_{0}, misses_{0}, lookups_{0};
};

}  // namespace tracs
