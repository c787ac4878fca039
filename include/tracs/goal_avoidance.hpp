// Goal-aware route refinement for the `stay` variant (a TRACS extension; the paper leaves goal
// parking open). Under `stay` a robot parked on its goal blocks every later robot whose route
// crosses that cell, and clearing it costs the parked robot a loop. Before scheduling, a route
// that would cross another robot's goal after that robot is expected to park there (expected
// arrival = the length of its route) is re-planned from the last decision cell before the
// crossing, with such crossings made expensive. Crossings with no cheap way around are kept;
// the scheduler's yields handle them.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct GoalAvoidOptions {
  std::int32_t park_penalty = 16;     // extra cost of crossing a parked robot's goal
  std::int32_t slack = 4;             // robots are expected to park this many steps early
  int repairs_per_route = 4;          // re-plans per route and pass
  int passes = 2;                     // passes over all robots (arrival estimates change)
  std::size_t max_expansions = 8192;  // per re-plan: only cheap ways round are worth it
};

struct GoalAvoidReport {
  std::int64_t late_crossings_before = 0;
  std::int64_t late_crossings_after = 0;
  std::int64_t rerouted = 0;
  bool interrupted = false;  // the time limit cut the refinement short
};

// Rewrites routes in place (robot order, deterministic). Every route keeps its start and goal
// and follows the allowed moves. Stops early (routes stay valid) once `stop` says time is up.
GoalAvoidReport avoid_parked_goals(const RoutingGraph& graph, const Instance& inst,
                                   std::vector<std::vector<Cell>>& routes,
                                   const GoalAvoidOptions& options = {}, const Termination* stop = nullptr);

}  // namespace tracs
