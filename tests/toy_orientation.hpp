// A throwaway traffic policy for router tests (NOT the graph builder of issue 3 item 1):
// every horizontal run of >= 2 free cells is one-way, east on even rows and west on odd ones;
// every vertical run likewise, south on even columns and north on odd ones.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs::test {

inline RoutingGraph toy_oriented_graph(const Grid& g) {
  std::vector<std::uint8_t> m(g.size(), 0);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Cell c = g.cell({x, y});
      if (!g.is_free(c)) continue;
      const bool h = g.is_free(Point{x - 1, y}) || g.is_free(Point{x + 1, y});
      const bool v = g.is_free(Point{x, y - 1}) || g.is_free(Point{x, y + 1});
      if (h) m[c] |= (y % 2 == 0) ? kEast : kWest;
      if (v) m[c] |= (x % 2 == 0) ? kSouth : kNorth;
    }
  }
  return RoutingGraph::from_moves(g, std::move(m));
}

}  // namespace tracs::test
