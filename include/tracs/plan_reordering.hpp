// Plan reordering: plan compression (plan_compression.hpp) that may also change the order in
// which two robots pass a cell. This is the switchable action dependency graph of Berndt et
// al. ("A Feedback Scheme to Reorder a Multi-Agent Execution Schedule by Persistently
// Optimizing a Switchable Action Dependency Graph", 2020), switched greedily during the replay.
//
// When a robot is ready for its next cell but the robot ordered before it there has yet to
// arrive, the two visits trade places, and so do their next visits for as long as both robots
// take the same cells in a row (a robot that overtakes another in a lane must stay ahead of it
// down the lane). A switch is kept only when the dependencies stay acyclic, so the replay
// cannot deadlock: the visits keep a topological order that each kept switch updates (Pearce
// and Kelly's dynamic topological sort, src/switchable_order.hpp), and a check searches only
// the visits placed between the two it orders, up to a budget. A robot's last visit (it parks
// there under `stay`) is never moved ahead. Moves stay between the same cells, so allowed
// moves stay allowed. Greedy switches can delay other robots, so the result is kept only
// when its flowtime is lower.
//
// Deterministic: the replay visits robots in index order and bounds work, not time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct ReorderOptions {
  // Visits one acyclicity check may search before the switch is given up (0: the pass is off).
  // warehouse-10-20-10-2-1 random-1..5 at N = 1000, staged: 256, 1,024 and 4,096 take the
  // flowtime down 5.2%, 5.3% and 4.8% in a median of 24, 23 and 28 ms.
  std::size_t check_budget = 1024;
  // After a refused switch a robot tries again this many steps later: the dependencies that
  // refused it rarely change in fewer (warehouse-10-20-10-2-1, N = 1000, random-1 staged: 1
  // step 287 ms, 16 steps 93 ms, the same flowtime within 0.1%).
  int retry_steps = 16;
};

struct ReorderReport {
  bool used = false;                                     // the planner ran it (PlanOptions::reorder)
  std::size_t switches = 0;                              // visits moved ahead (each pair of a run counts)
  std::size_t checks = 0;                                // acyclicity checks run
  std::int64_t flowtime_before = 0, flowtime_after = 0;  // sums of last entry steps
  bool improved = false;                                 // the reordered plan replaced the input
  bool cut_short = false;                                // the deadline passed: no switches from then on
  double ms = 0;                                         // set by the planner
};

// paths[i][t] as for compress_plan (a valid timed plan). Replaces them by the reordered plan
// (trailing waits dropped) when its flowtime is lower and returns the report.
// `stop` (may be null) is polled every step; once it is up the replay goes on without switches.
// A result longer than its step limit (when it has one) is not kept.
ReorderReport reorder_plan(std::vector<std::vector<Cell>>& paths, const ReorderOptions& options = {},
                           const Termination* stop = nullptr);

}  // namespace tracs
