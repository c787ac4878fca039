// Test helpers for the scheduler: hand-made maps and move masks, routes along allowed moves,
// and an independent plan check (vertex conflicts, swaps, allowed moves, both goal variants).
#pragma once

#include <fmt/format.h>

#include <sstream>
#include <string>
#include <vector>

#include "test_maps.hpp"
#include "tracs/cell_search.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/solution.hpp"

namespace tracs::testutil {

inline Grid grid_from(const std::vector<std::string>& rows) { return testing::grid_of(rows); }

// Every move between free neighbours allowed (a graph open in every direction).
inline RoutingGraph open_graph(const Grid& grid) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  for (Cell c = 0; c < static_cast<Cell>(mask.size()); ++c) {
    if (grid.is_free(c)) mask[static_cast<std::size_t>(c)] = kEast | kWest | kSouth | kNorth;
  }
  return RoutingGraph::from_moves(grid, std::move(mask));
}

// Rows drive east on even y and west on odd y, columns south on even x and north on odd x:
// the classic alternating street grid, restricted to free neighbours.
inline std::vector<std::uint8_t> alternating_moves(const Grid& g) {
  std::vector<std::uint8_t> m(g.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    if (!g.is_free(c)) continue;
    const Point p = g.point(c);
    const Move h = p.y % 2 == 0 ? kEast : kWest;
    const Move v = p.x % 2 == 0 ? kSouth : kNorth;
    if (g.step(c, h) != kNoCell) m[c] |= h;
    if (g.step(c, v) != kNoCell) m[c] |= v;
  }
  return m;
}

// Cells reachable from `root` along the mask (forward) or reaching it (backward).
inline std::vector<std::uint8_t> reach(const Grid& g, const std::vector<std::uint8_t>& m, Cell root,
                                       bool forward) {
  std::vector<std::uint8_t> seen(g.size(), 0);
  std::vector<Cell> stack{root};
  seen[root] = 1;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (Move mv : kMoves) {
      const Cell n = g.step(c, mv);
      if (n == kNoCell || seen[n]) continue;
      const bool link = forward ? (m[c] & mv) != 0 : (m[n] & opposite(mv)) != 0;
      if (!link) continue;
      seen[n] = 1;
      stack.push_back(n);
    }
  }
  return seen;
}

// Opens both directions around cells outside the strongly connected part of `root` until the
// free component of `root` is strongly connected (two-way segments appear where needed).
inline void make_strongly_connected(const Grid& g, std::vector<std::uint8_t>& m, Cell root) {
  for (int round = 0; round < 10000; ++round) {
    const auto fw = reach(g, m, root, true);
    const auto bw = reach(g, m, root, false);
    bool changed = false;
    for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
      if (!g.is_free(c) || (fw[c] && bw[c])) continue;
      for (Move mv : kMoves) {
        const Cell n = g.step(c, mv);
        if (n == kNoCell) continue;
        if ((fw[n] && bw[n]) || fw[c] || bw[c]) {
          if (!(m[c] & mv) || !(m[n] & opposite(mv))) changed = true;
          m[c] |= mv;
          m[n] |= opposite(mv);
        }
      }
    }
    if (!changed) return;
  }
}

inline std::vector<std::vector<Cell>> shortest_routes(const RoutingGraph& g, const Instance& inst) {
  CellSearch search(g);
  std::vector<std::vector<Cell>> routes(inst.size());
  for (std::size_t i = 0; i < inst.size(); ++i)
    search.find(inst.starts[i], inst.goals[i], SearchCosts{}, routes[i]);
  return routes;
}

// Every problem of the plan, empty when valid: starts, goals, moves along the graph's allowed
// moves, vertex conflicts and swaps, with stay / vanish occupancy after a path ends.
// With complete = false (a failed run's prefix) paths need not end on their goals.
inline std::vector<std::string> check_plan(const RoutingGraph& g, const Instance& inst, const Solution& sol,
                                           bool complete = true) {
  std::vector<std::string> errors;
  const std::size_t n = inst.size();
  if (sol.paths.size() != n) return {"wrong number of paths"};
  std::size_t horizon = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = sol.paths[i];
    if (p.empty()) return {fmt::format("robot {}: empty path", i)};
    if (p.front() != inst.starts[i]) errors.push_back(fmt::format("robot {}: wrong start", i));
    if (complete && p.back() != inst.goals[i])
      errors.push_back(fmt::format("robot {}: ends off its goal", i));
    for (std::size_t t = 1; t < p.size(); ++t) {
      if (p[t] != p[t - 1] && !g.allows(p[t - 1], p[t])) {
        errors.push_back(fmt::format("robot {}: move at step {} not allowed", i, t));
      }
    }
    if (sol.variant == Variant::kVanish) {
      for (std::size_t t = 0; t + 1 < p.size(); ++t) {
        if (p[t] == inst.goals[i]) {
          errors.push_back(fmt::format("robot {}: on its goal at {} but vanishes later", i, t));
          break;
        }
      }
    }
    horizon = std::max(horizon, p.size());
  }
  std::vector<std::int32_t> at(g.grid().size(), -1);
  std::vector<std::int64_t> stamp(g.grid().size(), -1);
  auto pos = [&](std::size_t i, std::size_t t) -> Cell {
    const auto& p = sol.paths[i];
    if (t < p.size()) return p[t];
    return sol.variant == Variant::kStay ? p.back() : kNoCell;
  };
  for (std::size_t t = 0; t < horizon && errors.size() < 20; ++t) {
    for (std::size_t i = 0; i < n; ++i) {
      const Cell c = pos(i, t);
      if (c == kNoCell) continue;
      if (stamp[c] == static_cast<std::int64_t>(t)) {
        errors.push_back(fmt::format("vertex conflict: robots {} and {} at step {}", at[c], i, t));
      }
      stamp[c] = static_cast<std::int64_t>(t);
      at[c] = static_cast<std::int32_t>(i);
    }
    if (t == 0) continue;
    for (std::size_t i = 0; i < n; ++i) {  // swap: j stood where i goes and goes where i stood
      const Cell a = pos(i, t - 1);
      const Cell b = pos(i, t);
      if (a == kNoCell || b == kNoCell || a == b || stamp[a] != static_cast<std::int64_t>(t)) continue;
      const std::size_t j = static_cast<std::size_t>(at[a]);
      if (j != i && pos(j, t - 1) == b) {
        errors.push_back(fmt::format("swap: robots {} and {} at step {}", i, j, t));
      }
    }
  }
  return errors;
}

}  // namespace tracs::testutil

namespace tracs::testutil {

// Streets: row y drives row_dir[y] (kEast, kWest or 0), column x drives col_dir[x].
inline std::vector<std::uint8_t> street_moves(const Grid& g, const std::vector<std::uint8_t>& row_dir,
                                              const std::vector<std::uint8_t>& col_dir) {
  std::vector<std::uint8_t> m(g.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    if (!g.is_free(c)) continue;
    const Point p = g.point(c);
    for (std::uint8_t d : {row_dir[p.y], col_dir[p.x]}) {
      for (Move mv : kMoves) {
        if ((d & mv) && g.step(c, mv) != kNoCell) m[c] |= mv;
      }
    }
  }
  return m;
}

inline Cell at(const Grid& g, int x, int y) { return g.cell({x, y}); }

}  // namespace tracs::testutil
