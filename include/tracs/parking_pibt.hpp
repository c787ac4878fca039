// Safe parking for `stay` on one-way aisles: PIBT (Okumura, Machida, Defago & Tamura, AIJ 2022)
// in which a robot on its goal parks for good only when its parked cell shuts nobody off.
//
// In a one-way aisle one cell wide, a parked robot blocks every cell behind it; a robot parked
// too early must be pushed off and drive a whole loop back, and that loop pushes off the next
// parked robot (the cascades that stop the EdgeScheduler and LaCAM on warehouse-10-20-10-2-1).
// Here a robot on its goal is *released* (parks, and becomes a wall) only when, with its cell
// walled, every other robot still has a way to its goal and none is shut in behind it; robots
// it would shut in that already stand on their own goals park with it. A released robot never
// moves again, so nothing cascades. Robots not yet released keep moving by PIBT, and three
// rules keep them from blocking the releases they wait for:
//   - a robot enters a dead end (cells with no way back to the rest) only to park there, and
//     only alone;
//   - a robot about to park reserves the cells its parked goal would shut in, so that nobody
//     else enters them and those inside drain out;
//   - a robot turned away from such cells drives on instead of waiting at their door.
//
// The planner runs it from the start when the EdgeScheduler's attempts end unsolved, and
// LaCAM (lacam.hpp) finishes what it leaves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tracs/plan_status.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct ParkingOptions {
  static constexpr std::size_t kAnyShadow = std::numeric_limits<std::size_t>::max();
  std::int64_t stall_steps = 600;       // ends (no_progress) when no robot parked for this many steps
  int claim_radius = 40;                // a robot this close to its goal reserves its shadow ...
  std::size_t max_shadow = kAnyShadow;  // ... when the shadow has at most this many cells
  int refresh_parks = 32;               // a distance table older than this many parks is rebuilt
  std::size_t max_memory_mb = 1024;     // it does not start when its distance tables (one per
                                        // robot, 4 B per cell) would need more
  std::uint64_t seed = 0;               // PIBT's tie-breaks
  bool swap = true;                     // PIBT's swap emulation (src/pibt_swap.hpp)
};

struct ParkingReport {
  bool used = false;                        // it ran (false: skipped for memory, or never asked)
  int tries = 0;                            // runs the planner made (this report: its best)
  PlanStatus status = PlanStatus::kSolved;  // solved: every robot on its goal
  std::int64_t steps = 0;                   // steps of the prefix it made
  std::size_t parked = 0;                   // robots released (parked for good) at the end
  std::size_t at_goal = 0;                  // robots on their goals at the end
  std::size_t group_parks = 0;              // releases that took shut-in robots along
  std::size_t release_tests = 0;
  // Unsolved: the robots left and what holds the ones that waited longest ("of the 112 left,
  // ...; robot 208 on its goal (129,13) would cut off robot 21's goal (117,13), ...").
  std::string stall;
  double ms = 0;
  std::vector<std::uint8_t> released;  // per robot: parked for good (its cell a wall)
};

// Plans `stay` from `starts` to `goals` (grid cells, distinct) along the graph's allowed moves.
// `paths` receives one timed path per robot, all of the same length: a complete plan when the
// status is kSolved, otherwise a valid prefix from which another planner may go on.
ParkingReport park_with_pibt(const RoutingGraph& graph, const std::vector<Cell>& starts,
                             const std::vector<Cell>& goals, const ParkingOptions& options,
                             const Termination& stop, std::vector<std::vector<Cell>>& paths);

}  // namespace tracs
