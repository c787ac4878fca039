// Cut cells from dominator trees (Cooper, Harvey and Kennedy, "A Simple, Fast Dominance
// Algorithm", 2001), for holding in place (held_in_place.hpp): which free cells, blocked
// alone, would leave a needed cell without its way from (or to) a root. Private to the library.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/routing_graph.hpp"

namespace tracs::staging_detail {

enum : std::uint8_t { kCutsNothing = 0, kCuts = 1, kUnreached = 2 };

// Whether the search goes u -> v (v = step(u, m)): along the graph's move (forward) or against
// the move v -> u (backward).
inline bool search_edge(const RoutingGraph& graph, Cell u, Move m, Cell v, bool forward) {
  return forward ? (graph.moves(u) & m) != 0 : (graph.moves(v) & opposite(m)) != 0;
}

// Over the free cells (free[c]) and, as leaves, the blocked free cells of the grid, from `root`
// along the graph's moves (forward) or against them: kCuts at c when c strictly dominates a
// cell with need[] set, that is when every way between the root and that cell passes c;
// kUnreached where the root has no way. Blocking c then takes exactly those cells' ways;
// blocking a kCutsNothing cell alone takes none.
std::vector<std::uint8_t> cutting_cells(const RoutingGraph& graph, const std::vector<std::uint8_t>& free,
                                        Cell root, const std::vector<std::uint8_t>& need, bool forward);

}  // namespace tracs::staging_detail
