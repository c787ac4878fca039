// One robot's fastest path to its goal among the others' fixed paths (the low level of
// prioritized planning): safe-interval path planning (Phillips and Likhachev, "SIPP: Safe
// Interval Path Planning for Dynamic Environments", ICRA 2011) along the routing graph's
// allowed moves. A state is a cell and one of its safe intervals (the steps between two
// robots' stays there), reached as early as possible; waiting is free within an interval, so
// long waits cost one state instead of one per step. A state leads to the first interval of
// each next cell it can get into; the later ones come from the same state at a later step
// (the robot waiting on), pushed as one more state. Vertex and swap conflicts are avoided,
// and the path ends on the goal in its last interval, from which nobody else stands there
// again, so the robot can stay (SPEC §1, `stay`); under `vanish` (SearchLimits::vanish) it
// ends the first time it reaches the goal, and the robot leaves.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "occupancy_table.hpp"
#include "tracs/goal_distances.hpp"
#include "tracs/termination.hpp"

namespace tracs::improve_detail {

// The last step a path may end on under `stop`'s step limit (none, or no `stop`: the largest
// step the occupancy table can hold).
inline std::int32_t search_horizon(const Termination* stop) {
  const std::int32_t most = kForever - 1;
  if (stop == nullptr || stop->max_steps() <= 0) return most;
  return static_cast<std::int32_t>(std::min<std::int64_t>(stop->max_steps(), most));
}

// The states one robot's search may expand when its caller sets no bound, on a graph of
// `cells` cells: the long waits of a crowded fleet need thousands, a big map more.
inline std::size_t default_max_expansions(std::size_t cells) {
  return std::max<std::size_t>(20'000, 4 * cells);
}

// Dense paths (MoveTable ids) as grid cells.
inline std::vector<std::vector<Cell>> cell_paths(const MoveTable& moves,
                                                 const std::vector<DensePath>& dense) {
  std::vector<std::vector<Cell>> out(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) {
    out[i].reserve(dense[i].size());
    for (std::int32_t v : dense[i]) out[i].push_back(moves.cell(v));
  }
  return out;
}

// A path of grid cells as dense ids, without its waits on its last cell; nothing when it is
// empty or leaves the graph's cells.
inline std::optional<DensePath> dense_path(const Grid& grid, const MoveTable& moves,
                                           const std::vector<Cell>& path) {
  DensePath p;
  p.reserve(path.size());
  for (const Cell c : path) {
    if (!grid.is_free(c) || moves.id(c) < 0) return std::nullopt;
    p.push_back(moves.id(c));
  }
  if (p.empty()) return std::nullopt;
  while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
  return p;
}

struct SearchLimits {
  std::int32_t horizon = 0;        // the path may not end after this step
  std::size_t max_expansions = 0;  // states expanded before the search gives up
  // 0: the fastest path (A* order). Else bounded-suboptimal, in the manner of a focal search:
  // the states whose f is within a bound are expanded nearest the goal first, and after every
  // `widen_after` expansions that have not found the goal the bound rises by one step.
  // While the goal is taken until late, every state that can still arrive by then ties, and the
  // exact search expands them all (17,222 of one search's 17,936 states at one f) before it
  // tries a later arrival; widening tries it after a few. The path found ends at most
  // expanded / widen_after steps after the fastest one.
  std::size_t widen_after = 0;
  // `vanish`: the robot leaves the floor on reaching its goal, so any arrival there ends the
  // path (the first one: a path never passes its goal before, as SPEC §1 asks).
  bool vanish = false;
};

class SpaceTimeSearch {
 public:
  explicit SpaceTimeSearch(const MoveTable& moves) : moves_(&moves) {}

  // dist.at(v): allowed moves from v to the goal (a whole table, or one labelled as the search
  // asks). Fills `out` (out[t], out.back() == goal) and
  // returns true, or returns false when no path ends within the limits. The robot stands on
  // `start` at step `from` (the path's steps before it are `start` in `out`; the caller has
  // its own way there).
  bool plan(const OccupancyTable& occ, const GoalDistances::Lazy& dist, std::int32_t start, std::int32_t goal,
            const SearchLimits& limits, DensePath& out, std::int32_t from = 0);
  std::size_t expanded() const { return expanded_; }

 private:
  struct Node {
    std::int32_t v, interval, t, parent;  // reached cell v's safe interval at step t
    bool dead;                            // another node reached it earlier
  };
  struct Open {
    std::uint64_t key;  // f above, h (moves left to the goal) below: one comparison for both
    std::int32_t t, node;
  };
  // What plan() was asked, and the bound of its widening.
  struct Query {
    const OccupancyTable* occ = nullptr;
    const GoalDistances::Lazy* dist = nullptr;
    const std::uint32_t* d = nullptr;  // dist's table, for cells it has labelled
    std::int32_t horizon = 0;          // SearchLimits::horizon
    std::int32_t ready = 0;            // the earliest step the robot can park on its goal
    bool widen = false;                // SearchLimits::widen_after > 0
    std::int32_t bound = 0;            // states with f up to it go to focal_
    std::size_t bound_from = 0;        // expanded_ when the bound was set
  };
  // The node that reached (v, interval) earliest so far, -1 when none: a reference into the
  // table, valid until the next call.
  std::int32_t& node_at(std::int32_t v, std::int32_t interval);
  void clear_nodes();
  // f: the earliest step the goal can be reached and kept from (v at t); consistent, as every
  // move takes a step and gets at most one cell closer.
  std::int32_t f_of(std::int32_t v, std::int32_t t) const {
    return std::max(t + static_cast<std::int32_t>(q_.d[v]), q_.ready);
  }
  static std::int32_t f_part(const Open& o) { return static_cast<std::int32_t>(o.key >> 32); }
  // The heaps' order, a after b: lowest f first, then nearest the goal, then the later step.
  // While the goal is taken until `ready` every state that can still make it ties at f = ready;
  // going near the goal to wait there finds the way in far sooner than waiting anywhere
  // (random-1, N = 1000, 3,000 neighbourhoods: 1.55-1.58x the lower bound against 1.66-1.73x
  // by the later step alone).
  struct Later {
    bool operator()(const Open& a, const Open& b) const { return a.key != b.key ? a.key > b.key : a.t < b.t; }
  };
  void to_focal(Open o);
  // A new node for (v, k) at step t, onto the open list (or focal_, within the bound).
  void enqueue(std::int32_t v, std::int32_t k, std::int32_t t, std::int32_t parent);
  // The bound rises to `to`: the open list's states up to it move to focal_.
  void raise(std::int32_t to);
  // (v, k) reached at step t, kept when no node reached it as early.
  void push(std::int32_t v, std::int32_t k, std::int32_t t, std::int32_t parent);
  // The states that node (on its cell until leave_by) leads to: the first safe interval next
  // door it can get into, and itself waiting on for a later one.
  void expand(std::int32_t node, std::int32_t leave_by);
  // The path that ends in node n (the goal), waits included, `start` before step `from`.
  void trace(const Node& n, std::int32_t start, std::int32_t from, DensePath& out) const;

  const MoveTable* moves_;
  std::vector<Node> nodes_;
  // Two heaps, one order, when exact: lowest f first, then lowest h, then the later step; all
  // states go to focal_. Widening: open_ holds the states above the bound in that order, focal_
  // those within it, lowest h first, then lowest f, then the later step.
  std::vector<Open> open_, focal_;
  // Per cell, a list of the intervals reached in this search (a search touches only a few of
  // a cell's intervals): head is valid when stamp == search_. And the interval a search last
  // looked up there: the next lookup is mostly the same one (only a hint, so one left from an
  // earlier search does no harm). One record per cell, as a state reads all three.
  struct Entry {
    std::int32_t interval, node, next;
  };
  struct CellSlot {
    std::uint32_t stamp = 0;
    std::int32_t head = -1;
    std::uint32_t hint = 0;
  };
  std::vector<Entry> entries_;
  std::vector<CellSlot> cells_;
  std::uint32_t search_ = 0;
  std::size_t expanded_ = 0;
  Query q_;
};

}  // namespace tracs::improve_detail
