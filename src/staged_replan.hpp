// Replanning a staged plan from its first half, the first step of plan improvement
// (plan_improvement.hpp; our addition, not in the TRACS paper).
//
// A staged plan (staging.hpp) sends every robot to a holding cell first and only then to its
// goal; the detour and the wait at the holding cell cost most of its flowtime. The first half
// alone (start -> holding cell, each robot staying there) is a plan in which nobody blocks an
// aisle. Taking it as a table of placeholders, each robot in turn is replanned straight from
// its start to its goal by safe-interval search around everyone else (robots already replanned
// on their new paths, the others on their first half): prioritized planning whose lower
// priorities wait out of the way in the open areas. The robots whose goals lie deepest (most
// moves from the holding cells) go first, so that a goal parked early walls in no later one.
// A robot that finds no direct path keeps its first half and goes on from its holding cell; one
// that finds neither takes its path in the staged plan, and the robots in that path's way are
// replanned around it, for a few rounds.
//
// warehouse-10-20-10-2-1, N = 1000, random-1..5 (`tracs plan --improve 3`, session 22): the
// staged plans' 2.19-2.29x the lower bound become 1.58-1.63x in 106-145 ms; from there the
// neighbourhood search reaches 1.5x after 0.32-0.56 s in all, against 1.18-2.18 s without it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "tracs/goal_distances.hpp"
#include "tracs/instance.hpp"
#include "tracs/plan_improvement.hpp"

namespace tracs::improve_detail {

struct ReplanLimits {
  std::int32_t horizon = 0;        // no path may end after this step
  std::size_t max_expansions = 0;  // per search
  std::size_t widen_after = 0;     // SearchLimits::widen_after of each search
  int rounds = 8;                  // of robots replanned around staged paths
  std::function<bool()> time_up;   // polled per robot; true ends the phase, the plan unchanged
  // Milliseconds the first pass may take (0: no bound); every 64 robots, and after every robot
  // once a twentieth of them is gone, it checks that at its pace so far it would finish within
  // them, and ends the phase (the plan unchanged) when not, so that the search after it keeps
  // most of the time on large fleets.
  double max_ms = 0;
};

// first_half[i]: robot i's path from its start to where it waits (it stays there), conflict
// free among all robots; paths: a valid stay plan; moves: the graph's MoveTable; dist: the
// robots' distance tables, which the search after this one goes on using. Replaces
// `paths` when the replanned plan has the lower flowtime and returns the flowtime of the plan
// it replaced (nothing when it kept it); `report` says how it went either way.
std::optional<std::int64_t> replan_from_first_half(const RoutingGraph& graph, const MoveTable& moves,
                                                   const Instance& inst,
                                                   const std::vector<std::vector<Cell>>& first_half,
                                                   std::vector<std::vector<Cell>>& paths, GoalDistances& dist,
                                                   const ReplanLimits& limits, ReplanReport& report);

}  // namespace tracs::improve_detail
