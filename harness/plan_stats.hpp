// Per-plan traffic figures computed from the timed paths alone, so they are the same for TRACS
// and for every peer planner (SPEC §2; paper Fig. 5).
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs::harness {

struct PlanStats {
  std::int64_t robots_at_goal = 0;            // robots whose path ends on their goal
  double success_rate = 0.0;                  // robots_at_goal / N
  std::int64_t cell_visits = 0;               // cells entered, summed over robots (the start not counted)
  std::int64_t held_events = 0;               // (robot, step) waits of a robot that moves again later
  std::vector<std::int32_t> visits_per_cell;  // entries per cell; sums to cell_visits
  std::vector<std::int32_t> held_per_cell;    // held events by the cell the robot waited on
};

// "Held" is read from the plan: a robot that waits at step t although it still has a move to
// make later was held by the coordination (a queue, a reservation, a headway, another robot).
// Final waits on the goal are not holds. Paths shorter than one step contribute nothing.
PlanStats plan_stats(const Grid& grid, const Instance& inst, const Solution& sol);

// Sum over robots of the BFS distance start -> goal on the undirected grid: a lower bound on
// the flowtime of any plan (SPEC §2).
std::int64_t flowtime_lower_bound(const Grid& grid, const Instance& inst);

}  // namespace tracs::harness
