// Staging (staging.hpp): holding cells, the reversed graph, the assignment and the join.
#include "tracs/staging.hpp"

#include <algorithm>

#include "tracs/grid_connectivity.hpp"

namespace tracs {
namespace {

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
void keep_goal_cells(const std::vector<std::int32_t>& slot, const Instance& inst,
                     std::vector<std::uint8_t>& taken, std::vector<Cell>& out) {
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const std::int32_t k = slot[inst.goals[i]];
    if (k < 0) continue;
    taken[static_cast<std::size_t>(k)] = 1;
    out[i] = inst.goals[i];
  }
}

}  // namespace

std::vector<Cell> assign_holding(const RoutingGraph& graph, const std::vector<Cell>& holding,
                                 const Instance& inst, const Termination& stop) {
  const Grid& grid = graph.grid();
  if (holding.size() < inst.size()) return {};
  std::vector<std::uint8_t> taken(holding.size(), 0);
  std::vector<Cell> out(inst.size(), kNoCell);
  std::vector<std::int32_t> slot(grid.size(), -1);
  for (std::size_t k = 0; k < holding.size(); ++k) slot[holding[k]] = static_cast<std::int32_t>(k);
  keep_goal_cells(slot, inst, taken, out);
  const std::vector<std::uint8_t>& moves = graph.move_mask();
  // A cell the search reaches leads to the goal; the robot reaches it when it is in the start's
  // strongly connected component.
  const StrongComponents comp = strong_components(grid, moves);
  std::vector<std::uint32_t> seen(grid.size(), 0);
  std::vector<Cell> queue;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (out[i] != kNoCell) continue;
    if (stop.time_up()) return {};
    // Breadth first from the goal against the moves, to the first free holding cell.
    const auto mark = static_cast<std::uint32_t>(i + 1);
    const std::int32_t home = comp.label[inst.starts[i]];
    queue.assign(1, inst.goals[i]);
    seen[inst.goals[i]] = mark;
    for (std::size_t head = 0; head < queue.size() && out[i] == kNoCell; ++head) {
      const Cell c = queue[head];
      const std::int32_t k = slot[c];
      if (k >= 0 && !taken[static_cast<std::size_t>(k)] && comp.label[c] == home) {
        taken[static_cast<std::size_t>(k)] = 1;
        out[i] = c;
        break;
      }
      for (Move m : kMoves) {
        const Cell d = grid.step(c, m);
        if (d == kNoCell || !grid.is_free(d) || seen[d] == mark || !(moves[d] & opposite(m))) continue;
        seen[d] = mark;
        queue.push_back(d);
      }
    }
    if (out[i] == kNoCell) return {};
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
