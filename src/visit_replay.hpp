// The replay behind plan compression and reordering (plan_compression.hpp,
// plan_reordering.hpp): each robot's cells without waits, replayed step by step, a visit
// entered once the previous visitor of its cell has moved on (in the same step is fine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs::replay_detail {

// Node v: robot robot[v]'s visit of cells[v]; robot r's nodes are first[r] .. first[r + 1] - 1.
struct Visits {
  std::vector<Cell> cells;
  std::vector<std::int32_t> robot;
  std::vector<std::int32_t> first;
  std::vector<std::int32_t> entered;  // the step each node is entered in the plan
  std::size_t makespan = 0;           // the longest path's length
  bool last_of_robot(std::int32_t v) const { return v + 1 == first[static_cast<std::size_t>(robot[v]) + 1]; }
};

Visits visits_of(const std::vector<std::vector<Cell>>& paths);

// pred[v]: the visit of cells[v] just before v in the plan (by entry step), or -1.
std::vector<std::int32_t> plan_order(const Visits& visits);

// The timed paths: each node's cell from its entry step `when[v]` until the next node's.
std::vector<std::vector<Cell>> paths_from(const Visits& visits, const std::vector<std::int32_t>& when);

// Replays from every robot on its first node; at[r] is the node robot r stands on, when[v] the
// step node v is entered. Before each step `before(step)` may change the order that
// `pred(v)` reports. False when a step moves no robot or `limit` steps pass.
template <class Pred, class Before>
bool replay(const Visits& vs, Pred pred, Before before, std::size_t limit, std::vector<std::int32_t>& at,
            std::vector<std::int32_t>& when) {
  const std::size_t n = vs.first.size() - 1;
  at.assign(vs.first.begin(), vs.first.end() - 1);
  when.resize(vs.cells.size());
  for (std::size_t r = 0; r < n; ++r) {
    if (vs.first[r] < vs.first[r + 1]) when[static_cast<std::size_t>(vs.first[r])] = 0;
  }
  std::vector<std::uint8_t> moves(n, 0);
  std::vector<std::int32_t> alive, dropped;  // alive: robots with nodes left, ascending
  for (std::size_t r = 0; r < n; ++r) {
    if (at[r] + 1 < vs.first[r + 1]) alive.push_back(static_cast<std::int32_t>(r));
  }
  // Robots that may move only if robot x does, this step: head[x], then next[...] (-1 ends).
  std::vector<std::int32_t> head(n, -1), next(n, -1);
  const auto gone = [&](std::int32_t v) { return at[vs.robot[v]] > v; };
  for (std::size_t step = 0; !alive.empty(); ++step) {
    if (step >= limit) return false;
    before(step, alive);
    // The largest set of robots that may move. A robot may not when its next cell's previous
    // visitor has yet to come, stays, or would swap with it; nor when that visitor may not.
    // Dropping runs along those dependencies once; a rotation keeps all its members.
    dropped.clear();
    for (std::int32_t r : alive) {
      moves[r] = 1;
      head[r] = -1;
    }
    for (std::int32_t r : alive) {
      const std::int32_t p = pred(at[r] + 1);
      if (p < 0 || gone(p)) continue;
      const std::int32_t q = vs.robot[p];
      if (at[q] == p && moves[q] && vs.cells[p + 1] != vs.cells[at[r]]) {
        next[r] = head[q];  // r moves only if q does
        head[q] = r;
      } else {
        dropped.push_back(r);
      }
    }
    for (std::int32_t r : dropped) moves[r] = 0;
    while (!dropped.empty()) {
      const std::int32_t x = dropped.back();
      dropped.pop_back();
      for (std::int32_t r = head[x]; r >= 0; r = next[r]) {
        if (moves[r]) {
          moves[r] = 0;
          dropped.push_back(r);
        }
      }
    }
    bool any = false;
    for (std::int32_t r : alive) {
      if (moves[r]) {
        when[++at[r]] = static_cast<std::int32_t>(step) + 1;
        any = true;
      }
    }
    if (!any) return false;
    std::erase_if(alive, [&](std::int32_t r) {
      if (at[r] + 1 < vs.first[r + 1]) return false;
      moves[r] = 0;  // done: no longer a robot others can follow this step
      return true;
    });
  }
  return true;
}

}  // namespace tracs::replay_detail
