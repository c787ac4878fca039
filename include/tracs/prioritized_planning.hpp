// Prioritized planning with priority promotion, an attempt of `stay` runs (our addition; the
// TRACS paper has no such stage). Robots are planned one at a time, in a priority order, each
// by safe-interval path planning (src/space_time_search.hpp) along the routing graph's allowed
// moves, around the fixed paths of the robots before it; a robot parks on its goal for good.
// When a robot finds no path, it moves to a random earlier place in the order (a seeded,
// deterministic choice) and planning goes on from that place. A randomized search
// over priority orders in the spirit of Bennewitz, Burgard and Thrun ("Finding and optimizing
// solvable priority schemes for decoupled path planning techniques for teams of mobile robots",
// Robotics and Autonomous Systems, 2002); the step, the robot that failed to a random earlier
// place, is our choice.
//
// Why: on small maps without open areas (most unsolved stress layouts) every corridor is a
// one-way lane and a robot parked too early walls in those behind it. The scheduler, safe
// parking and the configuration search stall there; a priority order that parks the deep goals
// first is what they miss. Under a fixed order every plan is collision-free by construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/plan_status.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct PrioritizedOptions {
  // States all searches of one call may expand together before it gives up (a bound on the
  // work, with the deadline): at most this many, and at most `per_robot_cell` per robot and
  // free cell, so that a tiny instance fails fast. Measured on the 28 stress instances that the
  // other attempts left unsolved in session 14: the 27 that this solves needed up to 28M states,
  // at most 760 per robot and cell (seed 965: 104 robots, 360 cells); seed 1556 (99 robots, 332
  // cells) needs 49.7M, 1,510 per robot and cell.
  std::size_t max_expansions = 50'000'000;
  std::size_t per_robot_cell = 2'000;
  // Of the time left before the deadline when it starts, the share it may use: the attempts
  // after it need the rest where it fails (stress seed 938, 456 robots: with all of the 10 s
  // it fails and leaves nothing for the scheduler re-run that solves it in 2.8 s).
  double time_share = 0.5;
  // States one robot's search may expand (0: max(20,000, 4 x the cells)).
  std::size_t search_expansions = 0;
  // Bytes of distance tables kept at once (GoalDistances::set_memory_bound); past them a table
  // is computed again per search.
  std::size_t table_memory_mb = 512;
  std::uint64_t seed = 1;  // of the promotions
};

struct PrioritizedReport {
  bool used = false;  // the planner came to it
  PlanStatus status = PlanStatus::kSolved;
  std::size_t orders = 0;         // priority orders tried (restarts + 1)
  std::size_t most_planned = 0;   // most robots any order placed
  std::size_t expanded = 0;       // states expanded, all searches
  std::int64_t last_failed = -1;  // the robot whose search failed last (-1: none)
  double ms = 0;
};

// Stay paths from inst.starts to inst.goals (paths[i][t], each robot stays on its last cell),
// or, when no order placed every robot within the limits (states, its share of the time),
// every robot at its start (kNoProgress), or kTimeLimit once `stop`'s deadline passed (polled
// per search). The step limit of `stop` bounds every path's length.
PrioritizedReport plan_prioritized(const RoutingGraph& graph, const Instance& inst,
                                   const PrioritizedOptions& options, const Termination& stop,
                                   std::vector<std::vector<Cell>>& paths);

}  // namespace tracs
