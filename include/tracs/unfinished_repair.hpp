// Repairing a `stay` run that the scheduler leaves a few robots short (our addition; the TRACS
// paper leaves goal parking open). When the watchdog stops a run with robots still on their
// way, those robots are planned again from their starts, one at a time, by safe-interval search
// (src/space_time_search.hpp) among everyone else's executed paths, each parked on its goal
// after its last step. A robot whose goal lies behind robots already parked on its way is
// replanned together with them: it first, then they, nearest its goal first, so that they park
// behind it. The configuration search (lacam.hpp) finishes what this leaves.
//
// warehouse-20-40-10-2-1, N = 1000, random-1..25 (session 31): the 18 runs the scheduler leaves
// 1-9 robots short are all repaired, in 6-37 ms each, where the configuration search took up
// to 601 ms (random-10: 28,861 configurations for 5 robots).
#pragma once

#include <cstddef>

#include "tracs/edge_scheduler.hpp"
#include "tracs/instance.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct RepairOptions {
  std::size_t up_to = 16;  // robots short the repair takes on (0: off)
  // Robots per free cell up to which it runs. In denser fleets the robots it plans one after
  // another wait for each other's goals, and the configuration search's plans are shorter
  // (regular stress seeds 1-2,000, session 31: with no bound 81 plans shorter and 108 longer,
  // up to 4.9x, 1.018x the flowtime of all solved plans; up to 10% of the free cells 4 shorter,
  // none longer).
  double max_density = 0.1;
  std::size_t group = 16;          // robots parked in one's way replanned with it (0: none)
  std::size_t max_expansions = 0;  // per search; 0: max(20,000, 4 x the graph's cells)
  std::size_t memory_mb = 64;      // distance tables kept; past it one is refilled per search
};

struct RepairReport {
  bool used = false;           // the run ended short by at most `up_to` robots and it ran
  bool solved = false;         // every robot short reached its goal; the run is solved
  std::size_t unfinished = 0;  // robots short when it began
  std::size_t direct = 0;      // of them, planned alone
  std::size_t grouped = 0;     // of them, planned with the robots in their way
  std::size_t moved = 0;       // robots that had finished, planned again in those groups
  double ms = 0;
};

// sched: a `stay` run that ended short (a valid prefix; finish[i] < 0 for the robots short).
// Makes it a solved plan and returns true when every robot short found a path; otherwise
// leaves it as it was.
bool repair_unfinished(const RoutingGraph& graph, const Instance& inst, const RepairOptions& options,
                       const Termination& stop, ScheduleResult& sched, RepairReport& report);

}  // namespace tracs
