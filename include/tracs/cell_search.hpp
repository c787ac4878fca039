// Shortest paths on the directed cell graph of a RoutingGraph (its allowed moves), where
// entering a cell may cost extra. The scheduler uses it for detours around parked robots and
// for the loops a parked robot drives to make way (TRACS paper, sec. II-C); the planner uses it
// as a route fallback. Reuses its arrays between searches: no allocation once warm.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tracs/bucket_queue.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs {

// Extra costs of entering a cell: a fixed penalty per cell, and a timed one for cells where a
// robot will be parked (its goal) from park_time[c] on, counted when the search reaches c at
// or after that step (t0 + moves so far).
struct SearchCosts {
  std::span<const std::int32_t> penalty;    // empty: none
  std::span<const std::int32_t> park_time;  // empty: none
  std::int32_t park_penalty = 0;
  std::int32_t t0 = 0;
  std::int32_t penalty_scale = 1;  // multiplies `penalty`
};

class CellSearch {
 public:
  explicit CellSearch(const RoutingGraph& graph);

  // Cheapest path from `from` to `to` (both included in `out`) along allowed moves. Entering
  // cell c costs 1 + penalty[c] (an empty span: no penalties). A* with the Manhattan heuristic,
  // ties broken by the last pushed (bucket_queue.hpp), so results are deterministic. Returns false (out
  // emptied) when `to` is unreachable or more than `max_expansions` cells (0: no bound) were expanded.
  bool find(Cell from, Cell to, std::span<const std::int32_t> penalty, std::vector<Cell>& out,
            std::size_t max_expansions = 0) {
    return find(from, to, SearchCosts{penalty, {}, 0, 0}, out, max_expansions);
  }
  bool find(Cell from, Cell to, const SearchCosts& costs, std::vector<Cell>& out,
            std::size_t max_expansions = 0);

  std::size_t last_expansions() const { return expansions_; }

 private:
  const RoutingGraph* graph_;
  int width_;
  // One record per cell: a search touches all of a cell's fields together (one cache line).
  struct Node {
    std::uint32_t seen = 0;    // cost, steps and parent are set in this search
    std::uint32_t closed = 0;  // expanded in this search
    std::int32_t cost = 0;
    std::int32_t steps = 0;  // moves along the best path, for timed costs
    Cell parent = kNoCell;
  };
  std::vector<Node> node_;
  std::uint32_t stamp_ = 0;
  BucketQueue open_;
  std::size_t expansions_ = 0;
};

}  // namespace tracs
