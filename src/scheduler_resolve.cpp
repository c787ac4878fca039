// One step's moves ("I move if my target is free or its occupant moves"). Every requesting
// robot points at the occupant of its target cell; with one target each, these pointers form
// chains that end in an empty cell or a robot that stays, and cycles.
//  1. Cycles of three or more robots rotate: their cells are taken by their own members, so
//     they win over any outside claimant (rotation is always progress). Cycles of two would be
//     swaps and stay.
//  2. From every empty target cell, and every cell vacated by a robot that moves, the cell goes
//     to the head of its queue of claimants: the longest-waiting robot, then the lowest id.
//     That robot moves and its own cell is vacated in turn.
// Each moving robot (s.active) is handled a bounded number of times: O(N) per step, no
// allocation.
#include "scheduler_state.hpp"

namespace tracs::sched {

namespace {

bool before(const State& s, std::int32_t a, std::int32_t b) {
  const std::int32_t wa = s.robots[a].wait;
  const std::int32_t wb = s.robots[b].wait;
  return wa != wb ? wa > wb : a < b;
}

void rotate_cycles(State& s) {
  for (const std::int32_t i : s.active) {
    if (s.req[i] != Request::kAsked) continue;
    s.stack.clear();
    std::int32_t cur = i;
    while (cur >= 0 && s.req[cur] == Request::kAsked) {
      s.req[cur] = Request::kOnStack;
      s.stack_at[cur] = static_cast<std::int32_t>(s.stack.size());
      s.stack.push_back(cur);
      cur = s.occ[s.want[cur]];
    }
    std::size_t cycle_from = s.stack.size();
    if (cur >= 0 && s.req[cur] == Request::kOnStack &&
        s.stack_at[cur] < static_cast<std::int32_t>(s.stack.size()) && s.stack[s.stack_at[cur]] == cur) {
      const auto at = static_cast<std::size_t>(s.stack_at[cur]);
      if (s.stack.size() - at >= 3) cycle_from = at;
    }
    for (std::size_t k = 0; k < s.stack.size(); ++k) {
      s.req[s.stack[k]] = k >= cycle_from ? Request::kMoves : Request::kVisited;
    }
  }
}

}  // namespace

void resolve_moves(State& s) {
  rotate_cycles(s);
  // Claimant lists per target cell (robots not already rotating).
  for (const std::int32_t i : s.active) {
    if (s.req[i] != Request::kVisited) continue;
    s.req[i] = Request::kAsked;
    const Cell c = s.want[i];
    if (s.claim_step[c] != s.t) {
      s.claim_step[c] = s.t;
      s.claim[c] = kNone;
    }
    s.next_claimant[i] = s.claim[c];
    s.claim[c] = i;
  }
  s.free_cells.clear();
  for (const std::int32_t i : s.active) {
    if (s.req[i] == Request::kAsked && s.occ[s.want[i]] < 0 && s.freed_step[s.want[i]] != s.t) {
      s.freed_step[s.want[i]] = s.t;
      s.free_cells.push_back(s.want[i]);
    }
  }
  for (std::size_t q = 0; q < s.free_cells.size(); ++q) {
    const Cell c = s.free_cells[q];
    if (s.claim_step[c] != s.t) continue;
    std::int32_t best = kNone;
    for (std::int32_t r = s.claim[c]; r >= 0; r = s.next_claimant[r]) {
      if (s.req[r] == Request::kAsked && (best < 0 || before(s, r, best))) best = r;
    }
    if (best < 0) continue;
    s.req[best] = Request::kMoves;
    const Cell vacated = s.robots[best].cell;
    if (s.freed_step[vacated] != s.t) {
      s.freed_step[vacated] = s.t;
      s.free_cells.push_back(vacated);
    }
  }
  for (const std::int32_t i : s.active) {
    if (s.req[i] == Request::kAsked) s.req[i] = Request::kStays;
  }
}

}  // namespace tracs::sched
