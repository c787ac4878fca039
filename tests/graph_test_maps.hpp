// Helpers shared by the routing-graph builder tests: maps from strings, mask dumps, and an
// independent reachability check (plain BFS over the allowed moves).
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "test_maps.hpp"
#include "tracs/grid.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs::testing {

// The mask as `tracs graph --json` writes it: one hex digit per cell.
inline std::vector<std::string> mask_rows(const RoutingGraph& g) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::vector<std::string> rows;
  for (int y = 0; y < g.grid().height(); ++y) {
    std::string row;
    for (int x = 0; x < g.grid().width(); ++x) row += kHex[g.moves(g.grid().cell({x, y}))];
    rows.push_back(row);
  }
  return rows;
}

// Cells reachable from s by allowed moves.
inline std::vector<std::uint8_t> reachable(const RoutingGraph& g, Cell s) {
  std::vector<std::uint8_t> seen(g.grid().size(), 0);
  std::vector<Cell> queue{s};
  seen[s] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (Move m : kMoves) {
      const Cell n = g.grid().step(queue[head], m);
      if (n != kNoCell && !seen[n] && g.allows(queue[head], n)) {
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return seen;
}

// Number of ordered pairs (a, b) of free cells in one region where b is not reachable from a.
inline long long unreachable_pairs(const RoutingGraph& g) {
  const Components regions = connected_components(g.grid());
  long long missing = 0;
  for (Cell a = 0; a < static_cast<Cell>(g.grid().size()); ++a) {
    if (!g.grid().is_free(a)) continue;
    const std::vector<std::uint8_t> seen = reachable(g, a);
    for (Cell b = 0; b < static_cast<Cell>(g.grid().size()); ++b) {
      if (regions.label[b] == regions.label[a] && !seen[b]) ++missing;
    }
  }
  return missing;
}

// Strong connectivity checked without Tarjan: from one cell of each region, a forward BFS
// over allowed moves and a backward one (over moves into the cell) both cover the region.
inline bool strongly_connected_by_bfs(const RoutingGraph& g) {
  const Grid& grid = g.grid();
  const Components regions = connected_components(grid);
  std::vector<std::uint8_t> root_done(regions.size.size(), 0);
  for (Cell s = 0; s < static_cast<Cell>(grid.size()); ++s) {
    if (!grid.is_free(s) || root_done[regions.label[s]]) continue;
    root_done[regions.label[s]] = 1;
    for (bool forward : {true, false}) {
      std::vector<std::uint8_t> seen(grid.size(), 0);
      std::vector<Cell> queue{s};
      seen[s] = 1;
      for (std::size_t head = 0; head < queue.size(); ++head) {
        for (Move m : kMoves) {
          const Cell n = grid.step(queue[head], m);
          const bool ok = forward ? g.allows(queue[head], n) : g.allows(n, queue[head]);
          if (n != kNoCell && !seen[n] && ok) {
            seen[n] = 1;
            queue.push_back(n);
          }
        }
      }
      if (static_cast<std::int32_t>(queue.size()) != regions.size[regions.label[s]]) return false;
    }
  }
  return true;
}

}  // namespace tracs::testing
