// Tail shortening: the robots that finish last in a solved `stay` plan, replanned by
// safe-interval search among everyone else's fixed paths (our addition, not in the TRACS paper).
//
// A plan's makespan is often set by a few robots: the last ones the finishing search
// (lacam.hpp) moved, which wander, or robots the scheduler held behind a parked one. Each
// round takes the robot that finishes last and searches for it alone for a path that ends
// earlier; when there is none, it replans that robot together with the robots around it (those
// crossing its goal last and those on its shortest route; the neighbourhoods of
// plan_improvement.hpp; the last two of four tries twice as large), first with that robot
// planned first, then in random orders; and when those fail while the robot still ends far
// past the trigger's step, together with the other robots that finish late, latest first,
// eight and then sixteen of them. It keeps new paths whenever their sum is lower, and a round
// counts when the robot ends earlier. The pass ends when the last robot cannot be moved
// earlier that way, or at its bounds. Every plan it keeps is valid; moves follow the routing
// graph's allowed moves.
//
// warehouse-20-40-10-2-1 at N = 1000 (the scheduler and its search made the plans): random-1's
// makespan 1,109 -> 433 and flowtime 207,757 -> 202,086 in 34 searches, 29-53 ms; random-24's
// 912 -> 435 and random-25's 812 -> 409, which only the late group moves.
//
// Deterministic: bounded by searches, never by time (the deadline only cuts it short).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct TailOptions {
  bool enabled = true;
  // The pass runs only when the makespan is more than `ratio` times the median of the robots'
  // finish steps (0: always). Where the scheduler and its search leave robots finishing late
  // it is 2.7-5.8 on warehouse-20-40-10-2-1 at N = 1000 (random-1, 6, 24), 4.1-11.9 on the
  // 207x457 preset at 1,000 and 1,600 robots and 4.5-9.3 on the 81x125 preset at 200 and 400.
  // Staged plans end evenly, and the pass gains little there for its cost: 1.25-1.39 on
  // warehouse-10-20-10-2-1 at N = 500 and 1000, 1.56-1.83 on the big presets (on 307x927 at
  // 3,500 and 5,000 robots it took 56-77 ms for 0.05-0.1% of flowtime and no step of makespan).
  double ratio = 2.0;
  std::size_t max_searches = 256;  // searches in all (a neighbourhood's counts once)
  std::size_t group_tries = 4;     // neighbourhoods tried for a robot that cannot go alone
  std::size_t neighborhood = 8;    // robots in one of them (twice as many in the second half)
  // When those fail and the last robot finishes more than 1.5 times after the trigger's step
  // (`ratio` times the median): the robots finishing after that step, latest first,
  // `neighborhood` and then twice as many of them, replanned together.
  bool late_group = true;
  // When the last robot cannot be moved earlier: the latest of the robots finishing more than
  // 1.5 times after the trigger's step that has not been tried in vain since a robot last moved
  // is tried instead, its group's paths ending by the makespan, until none is left (session 29).
  // A robot moved earlier can free the way for the last one, which is then tried again. Regular
  // stress seeds 1-2,000: 23 plans shorter, none longer, 0.986x the flowtime over all solved
  // plans, median makespan of the 23 0.43x (seed 1712: 1,770 -> 59); warehouse-20-40-10-2-1 at
  // N = 500 and 1000 unchanged. For every late robot instead (not only the far ones): 117
  // shorter, 0.977x, but warehouse-20-40 at N = 500 took 66-156 ms instead of 22-29 ms.
  bool beyond_last = true;
  // States one search may expand before it gives up (0: the larger of 20,000 and four per
  // cell of the routing graph, the bound of the replanning in plan_improvement.hpp).
  std::size_t max_expansions = 0;
  std::uint64_t seed = 0;  // the neighbourhoods' random tie-breaks and replanning orders
};

struct TailReport {
  bool used = false;  // the plan's end was uneven enough (TailOptions::ratio) and the pass ran
  std::size_t searches = 0, shortened = 0;  // rounds run, and those that moved the last robot earlier
  std::size_t late_kept = 0;                // of those, by the group of late robots
  std::int64_t makespan_before = 0, makespan_after = 0;
  std::int64_t finish_median = 0;  // of the finish steps given: the trigger's yardstick
  std::int64_t flowtime_before = 0, flowtime_after = 0;
  bool cut_short = false;  // the deadline of `stop` ended it
  double ms = 0;
};

// paths[i][t]: a valid `stay` plan in which every robot ends on inst.goals[i]. Shortens it in
// place (when it changes the plan, each path then ends at the robot's finish step) and returns
// the report; `stop` (may be null) bounds the time and the steps.
TailReport shorten_tail(const RoutingGraph& graph, const Instance& inst,
                        std::vector<std::vector<Cell>>& paths, const TailOptions& options = {},
                        const Termination* stop = nullptr);

}  // namespace tracs
