// The visit order behind plan reordering (plan_reordering.hpp): each cell's visits as a
// doubly linked list whose neighbours may trade places, and the check that keeps the waits
// between visits acyclic, so that the replay cannot deadlock.
//
// Event v (robot robot[v] enters node v) waits for v - 1 and for the previous visitor of
// cells[v] to enter its next node; only events not yet replayed matter. The events keep a
// topological order, updated at each kept switch by the dynamic topological sort of Pearce
// and Kelly ("A dynamic topological sort algorithm for directed acyclic graphs", JEA 2006): a
// new wait x -> z against the order searches only the events placed between z and x. The
// unbounded search from the changed events it replaces explored most of the rest of the plan
// (warehouse-10-20-10-2-1 random-1, N = 1000 staged: about 50 ms of the pass's 60).
//
// A valid plan's waits go forward in time or stay within a step (a robot follows another into
// the cell it leaves), so their only cycles are rings of robots turning in one step. Until it
// has turned, a ring is one unit of the order (its events move together in the replay), and a
// switch that would change a ring's own waits is refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "visit_replay.hpp"

namespace tracs::replay_detail {

class SwitchableOrder {
 public:
  // pred as from plan_order(vs); `at` is the replay's position of each robot (read only).
  SwitchableOrder(const Visits& vs, std::vector<std::int32_t> pred, const std::vector<std::int32_t>& at);

  std::int32_t pred(std::int32_t v) const { return prev_[v]; }
  // Once per replay step, before any switch: builds the order at the first call. False when
  // the plan's waits have a cycle that is no ring.
  bool advance();

  // Node w's visit ahead of p's (p just before it), then w + k ahead of p + k while both
  // robots go on through the same cells in the same order. Kept when no cycle results and
  // the check visits at most `budget` events; returns the visits moved ahead (0: refused).
  // `checks` counts the checks run.
  std::size_t try_switch(std::int32_t p, std::int32_t w, std::size_t budget, std::size_t& checks);

 private:
  bool done(std::int32_t v) const { return at_[vs_.robot[v]] >= v; }
  bool in_open_ring(std::int32_t v) const { return ring_of_[v] >= 0 && !done(v); }
  void swap_adjacent(std::int32_t a, std::int32_t b);
  std::int32_t successor(std::int32_t y, int k) const;
  std::int32_t predecessor(std::int32_t z, int k) const;
  void find_rings();
  bool topological_order();
  bool insert_waits(std::size_t budget);
  bool insert_wait(std::int32_t x, std::int32_t z, std::size_t budget, std::size_t& visited);
  // The unit of event v: v, or the first event of its open ring.
  std::int32_t unit(std::int32_t v) const {
    return ring_of_[v] >= 0 ? rings_[static_cast<std::size_t>(ring_of_[v])].front() : v;
  }
  // f(w) for each unit w that waits for unit u (each_next) or that u waits for (each_prev).
  template <class F>
  void each_next(std::int32_t u, F&& f) const {
    each_event(u, [&](std::int32_t y) {
      for (int k = 0; k < 2; ++k) {
        if (const std::int32_t z = successor(y, k); z >= 0) f(unit(z));
      }
    });
  }
  template <class F>
  void each_prev(std::int32_t u, F&& f) const {
    each_event(u, [&](std::int32_t z) {
      for (int k = 0; k < 2; ++k) {
        if (const std::int32_t y = predecessor(z, k); y >= 0) f(unit(y));
      }
    });
  }
  template <class F>
  void each_event(std::int32_t u, F&& f) const {
    if (ring_of_[u] < 0) return f(u);
    for (const std::int32_t v : rings_[static_cast<std::size_t>(ring_of_[u])]) f(v);
  }
  template <bool Forward, class Within>
  bool collect(std::int32_t from, std::uint32_t stamp, std::size_t budget, std::size_t& visited,
               std::vector<std::int32_t>& out, Within within, std::int32_t stop);
  void place(std::vector<std::int32_t>& set, std::vector<std::pair<std::int32_t, std::int32_t>>& out) const;

  const Visits& vs_;
  const std::vector<std::int32_t>& at_;
  std::vector<std::int32_t> prev_, next_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint8_t> pending_;  // a root whose new wait is not in ord_ yet
  std::vector<std::int32_t> ord_;      // a topological order of the events not replayed
  bool built_ = false, ordered_ = false;
  std::vector<std::int32_t> ring_of_;             // the ring an event belongs to, or -1
  std::vector<std::vector<std::int32_t>> rings_;  // each ring's events
  std::vector<std::pair<std::int32_t, std::int32_t>> switched_;
  std::vector<std::int32_t> roots_, ahead_, behind_, places_;
  std::vector<std::pair<std::int32_t, std::int32_t>> ahead_placed_, behind_placed_;  // (place, event)
  std::vector<std::pair<std::int32_t, std::int32_t>> log_;  // (event, its place before this switch)
};

}  // namespace tracs::replay_detail
