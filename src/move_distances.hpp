// Allowed moves from the nearest of several cells to every cell: one breadth-first search along
// the routing graph's moves from all of them at once. Private to the library (staging's
// choosing order, the replanning's order).
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/routing_graph.hpp"

namespace tracs {

// dist[c]: moves from the nearest source to c along the graph's moves, -1 where none reaches.
inline std::vector<std::int32_t> moves_from_nearest(const RoutingGraph& graph,
                                                    const std::vector<Cell>& sources) {
  const Grid& grid = graph.grid();
  std::vector<std::int32_t> dist(grid.size(), -1);
  std::vector<Cell> queue;
  for (const Cell c : sources) {
    if (dist[c] == 0) continue;
    dist[c] = 0;
    queue.push_back(c);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    for (Move m : kMoves) {
      if (!(graph.moves(c) & m)) continue;
      const Cell d = grid.step(c, m);
      if (dist[d] >= 0) continue;
      dist[d] = dist[c] + 1;
      queue.push_back(d);
    }
  }
  return dist;
}

}  // namespace tracs
