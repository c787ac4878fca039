// Staging (staging.hpp): holding cells, the reversed graph, the assignment and the join.
#include "tracs/staging.hpp"

#include <algorithm>
#include <limits>

#include "tracs/grid_connectivity.hpp"

namespace tracs {
namespace {

constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max();

// Moves along the mask from `source` (forward) or to it (backward), kFar where none.
void bfs(const Grid& grid, const std::vector<std::uint8_t>& moves, Cell source, bool backward,
         std::vector<std::int32_t>& dist, std::vector<Cell>& queue) {
  std::fill(dist.begin(), dist.end(), kFar);
  queue.assign(1, source);
  dist[source] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d == kNoCell || !grid.is_free(d) || dist[d] != kFar) continue;
      if (!(backward ? (moves[d] & opposite(m)) : (moves[c] & m))) continue;
      dist[d] = dist[c] + 1;
      queue.push_back(d);
    }
  }
}

bool open_3x3(const Grid& grid, Point p) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const Point q{p.x + dx, p.y + dy};
      if (!grid.contains(q) || !grid.is_free(grid.cell(q))) return false;
    }
  }
  return true;
}

// The other free cells stay one strongly connected piece per free region they form.
bool rest_connected(const RoutingGraph& graph, const std::vector<Cell>& holding) {
  const Grid& grid = graph.grid();
  std::vector<std::uint8_t> free(grid.size(), 0), moves = graph.move_mask();
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) free[c] = grid.is_free(c) ? 1 : 0;
  for (Cell h : holding) free[h] = 0;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (!free[c] || d == kNoCell || !free[d]) moves[c] &= static_cast<std::uint8_t>(~m);
    }
  }
  const Grid rest(grid.width(), grid.height(), free);
  std::int32_t regions = 0;
  bridge_moves(rest, &regions);
  return strong_components(rest, moves).count == regions;
}

}  // namespace

std::vector<Cell> holding_cells(const RoutingGraph& graph, int period) {
  const Grid& grid = graph.grid();
  std::vector<Cell> best;
  if (period < 2) return best;
  for (int ry = 0; ry < period; ++ry) {
    for (int rx = 0; rx < period; ++rx) {
      std::vector<Cell> cells;
      for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
        const Point p = grid.point(c);
        if (p.x % period == rx || p.y % period == ry || !grid.is_free(c) || !open_3x3(grid, p)) continue;
        cells.push_back(c);
      }
      if (cells.size() > best.size() && rest_connected(graph, cells)) best = std::move(cells);
    }
  }
  return best;
}

RoutingGraph reversed_graph(const RoutingGraph& graph) {
  const Grid& grid = graph.grid();
  std::vector<std::uint8_t> moves(grid.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d != kNoCell && grid.is_free(d) && (graph.moves(d) & opposite(m))) moves[c] |= m;
    }
  }
  return RoutingGraph::from_moves(grid, std::move(moves));
}

namespace {

// A robot whose goal is a holding cell keeps it: its backward half is empty.
void keep_goal_cells(const Grid& grid, const std::vector<Cell>& holding, const Instance& inst,
                     std::vector<std::uint8_t>& taken, std::vector<Cell>& out) {
  std::vector<std::int32_t> slot(grid.size(), -1);
  for (std::size_t k = 0; k < holding.size(); ++k) slot[holding[k]] = static_cast<std::int32_t>(k);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const std::int32_t k = slot[inst.goals[i]];
    if (k < 0) continue;
    taken[static_cast<std::size_t>(k)] = 1;
    out[i] = inst.goals[i];
  }
}

}  // namespace

std::vector<Cell> assign_holding(const RoutingGraph& graph, const std::vector<Cell>& holding,
                                 const Instance& inst, const StagingOptions& options,
                                 const Termination& stop) {
  const Grid& grid = graph.grid();
  if (holding.size() < inst.size()) return {};
  std::vector<std::uint8_t> taken(holding.size(), 0);
  std::vector<Cell> out(inst.size(), kNoCell);
  keep_goal_cells(grid, holding, inst, taken, out);
  std::vector<std::int32_t> from_start(grid.size()), to_goal(grid.size());
  std::vector<Cell> queue;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (out[i] != kNoCell) continue;
    if (stop.time_up()) return {};
    bfs(grid, graph.move_mask(), inst.starts[i], false, from_start, queue);
    bfs(grid, graph.move_mask(), inst.goals[i], true, to_goal, queue);
    std::int64_t best_cost = std::numeric_limits<std::int64_t>::max();
    std::size_t best = holding.size();
    for (std::size_t k = 0; k < holding.size(); ++k) {
      const Cell h = holding[k];
      if (taken[k] || from_start[h] == kFar || to_goal[h] == kFar) continue;
      const std::int64_t cost = std::int64_t{from_start[h]} + std::int64_t{options.goal_weight} * to_goal[h];
      if (cost < best_cost) {
        best_cost = cost;
        best = k;
      }
    }
    if (best == holding.size()) return {};
    taken[best] = 1;
    out[i] = holding[best];
  }
  return out;
}

std::vector<std::vector<Cell>> join_halves(const std::vector<std::vector<Cell>>& forward,
                                           const std::vector<std::vector<Cell>>& backward) {
  std::size_t t1 = 0, t2 = 0;
  for (const auto& p : forward) t1 = std::max(t1, p.size());
  for (const auto& p : backward) t2 = std::max(t2, p.size());
  std::vector<std::vector<Cell>> joined(forward.size());
  for (std::size_t i = 0; i < forward.size(); ++i) {
    auto& p = joined[i];
    p = forward[i];
    p.resize(t1, p.back());
    std::vector<Cell> back = backward[i];
    back.resize(t2, back.back());
    // back.back() is h_i, where p ends: skip it once.
    p.insert(p.end(), back.rbegin() + 1, back.rend());
    while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
  }
  return joined;
}

}  // namespace tracs
