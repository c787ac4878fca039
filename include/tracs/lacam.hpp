// LaCAM, lazy constraints addition search for MAPF (Okumura, "LaCAM: Search-Based Algorithm for
// Quick Multi-Agent Pathfinding", AAAI 2023), over the routing graph's allowed moves.
//
// A depth-first search over configurations whose successors come from PIBT (pibt.hpp); when a
// configuration is met again, constraints that pin one more robot to one more cell are added
// lazily, so every successor is eventually tried: the search is complete on the directed graph
// (it ends with a plan, or with kNoRoute once every reachable configuration was seen), bounded
// by the termination condition and a node limit.
//
// TRACS uses it for the `stay` variant, where goal parking in one-way aisles has no local rule
// that is always right (EdgeScheduler's yields can evict each other forever), and to finish a
// run the EdgeScheduler's watchdog stopped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracs/plan_status.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/solution.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct LacamOptions {
  Variant variant = Variant::kStay;
  std::uint64_t seed = 0;           // tie-breaks in PIBT and the order of constraint cells
  std::size_t max_nodes = 20000;    // configurations kept before giving up
  std::size_t max_memory_mb = 512;  // ... and at most about this much memory for them
  // Extra cost of entering another robot's goal in the distances PIBT ranks cells by (stay):
  // robots go round cells that will be parked on when the way round is short.
  int goal_penalty = 16;
  // PIBT's swap emulation on two-way links (pibt.hpp); off only to measure what it buys.
  bool swap = true;
  // When a successor is a configuration met before, the search goes on from the start instead
  // of from it with this probability (seeded, so deterministic), as LaCAM3 does. Without it the
  // depth-first search follows PIBT round the same circles ever deeper; on a tree-shaped maze
  // (examples/layouts/maze-33-33-1) it then finds no plan for 10 robots in 5 s, with 0.01 one
  // in 4-194 ms (0.1 and 0.3: fewer solved; docs/planner.md, *The search's restarts*).
  double restart = 0.01;
  // A partial target: when `required` is not empty, the search ends at the first configuration
  // in which every robot with required[i] != 0 is at rest (on its goal, or gone under vanish)
  // and at least `extra` of the others are too.
  std::vector<std::uint8_t> required;
  std::size_t extra = 0;
};

struct LacamStats {
  std::size_t nodes = 0;       // configurations generated
  std::size_t expansions = 0;  // constraint nodes tried
  std::size_t revisits = 0;    // successors that were already known
};

struct LacamResult {
  PlanStatus status = PlanStatus::kSolved;
  std::string message;
  // paths[i][t]: robot i's cell at step t. Under kVanish a path ends on its goal.
  std::vector<std::vector<Cell>> paths;
  LacamStats stats;
};

// From `starts` to `goals` (grid cells, one per robot). Under kVanish a start of kNoCell is a
// robot that has already left.
LacamResult lacam_solve(const RoutingGraph& graph, const std::vector<Cell>& starts,
                        const std::vector<Cell>& goals, const LacamOptions& options, const Termination& stop);

// What the search added to a scheduled run.
struct FinishReport {
  bool used = false;  // the run was unfinished and the search ran
  int attempt = 0;    // the planner's attempt it belongs to (planner.hpp)
  PlanStatus status = PlanStatus::kSolved;
  std::int64_t from_step = 0;  // the step the search started from
  std::int64_t steps = 0;      // steps it appended
  int stages = 0;              // searches run (each brings at least one more robot home)
  std::size_t unfinished = 0;  // robots not at their goal when it started
  LacamStats stats;
  double ms = 0;
};

// Continues `paths` (a valid timed prefix under `options.variant`: stay paths end where the
// robot stands, vanish paths of robots that left end on their goals) from the configuration at
// its last step, in stages: each search brings at least one more robot to rest and keeps those
// already there, and its plan is appended. On success every robot ends at its goal; otherwise
// `paths` is a longer valid prefix (the stages that succeeded). `stop` bounds the searches
// (its step limit counts from step 0 of the prefix).
FinishReport finish_with_lacam(const RoutingGraph& graph, const std::vector<Cell>& goals,
                               std::vector<std::vector<Cell>>& paths, const LacamOptions& options,
                               const Termination& stop);

}  // namespace tracs
