// Anytime plan improvement by large neighbourhood search: Li, Chen, Harabor, Stuckey and Koenig,
// "Anytime Multi-Agent Path Finding via Large Neighborhood Search" (IJCAI 2021, MAPF-LNS).
//
// Starting from a valid plan (`stay`, or `vanish` with ImproveOptions::variant), each
// iteration takes a few robots out (a neighbourhood), replans them one after another in a
// random order by space-time A* among everyone else's fixed paths, and keeps the new paths only
// when their sum of finish steps is lower. Every intermediate plan is valid, so the search can
// stop at any time. Neighbourhoods come from three rules chosen adaptively by how much they
// have gained: the most delayed robot with the robots in its way (its goal crossed late, its
// shortest route occupied), robots passing one area of the map, and robots at random. Moves
// follow the routing graph's allowed moves.
//
// Deterministic for a seed (and a number of threads) when bounded by iterations rather than time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/solution.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct ImproveOptions {
  // The plan's goal variant (solve() sets it from PlanOptions::variant). Under `vanish` a robot
  // leaves the floor at its goal: nobody parks, and a replanned path ends where it first
  // reaches its goal.
  Variant variant = Variant::kStay;
  double time_s = 5.0;           // wall time for the search (<= 0: no bound but `iterations`)
  std::size_t iterations = 0;    // neighbourhoods tried before stopping (0: until the time)
  std::size_t neighborhood = 8;  // robots replanned together
  // One robot's search gives up after expanding this many states (warehouse-10-20-10-2-1, N = 1000,
  // random-1, 5 s: 1.47x the lower bound with 2,500 or 5,000, 1.56x with 10,000).
  std::size_t max_expansions = 5000;
  std::uint64_t seed = 0;
  // Searchers replanning at once, in rounds: each round a few neighbourhoods per searcher,
  // the gains taken in order where they still fit (1: the plain loop).
  std::size_t threads = 1;
  // Given the first half of a staged plan: first replan every robot from it, one at a time
  // (src/staged_replan.hpp), and keep that plan when it is shorter; the search goes on from the
  // better of the two. Within the same time and deadline; when timed, it gives up early where
  // it would take more than `replan_share` of the time (large fleets).
  bool replan_first_half = true;
  double replan_share = 0.8;
  // The replanning's searches go bounded-suboptimal after this many expansions, allowing one
  // step later per as many more (0: the fastest paths; SearchLimits in
  // src/space_time_search.hpp). warehouse-10-20-10-2-1, N = 1000, random-1..5: 33% fewer states
  // for a flowtime within 0.1% (639,466 -> 639,882 in all). The neighbourhoods' searches stay
  // exact: widened there too, 1,000 neighbourhoods ended 0.5% shorter on those five, but on the
  // stress runs with `--improve-iterations 50` three plans came out 19-98% longer (the tail
  // shortening after them no longer found its way), +3.2% over all 338.
  std::size_t replan_widen_after = 1000;
};

// The replanning from a staged plan's first half (ImproveOptions::replan_first_half).
struct ReplanReport {
  bool used = false;  // a first half was given and the phase ran
  bool kept = false;  // its plan was shorter and replaced the one given
  // The time ran out before it was done, or would have (at the pace of its first robots, past
  // its share of the time); the plan given stays. Else when not kept: the rounds ran out with
  // robots still stuck, or its plan was not shorter.
  bool cut_short = false;
  // Robots by their new path: straight from the start, by way of their first half, or their
  // path in the plan given (then the robots in its way were replanned around it, in rounds).
  std::size_t direct = 0, via_holding = 0, staged = 0, rounds = 0;
  std::int64_t flowtime = 0;  // of its plan, when it made one
  double ms = 0;
};

struct ImproveReport {
  bool used = false;  // the planner ran it (PlanOptions::improve)
  std::size_t iterations = 0, accepted = 0;
  std::array<std::size_t, 3> accepted_by{};  // by rule: delayed robot, area, random
  std::size_t accepted_small_cap = 0;        // of them, with the smaller search bound (lns.hpp)
  std::int64_t flowtime_before = 0, flowtime_after = 0;
  bool cut_short = false;  // the deadline of `stop` (not the budget or the bound) ended it
  ReplanReport replan;     // the replanning before the search, when it ran
  double ms = 0;
  // The anytime profile: (ms since the phase began, flowtime) at the start, after the first
  // gain in each 50 ms, and at the end.
  std::vector<std::pair<double, std::int64_t>> trace;
};

// paths[i][t]: a valid plan of options.variant in which every robot ends on inst.goals[i].
// Improves it in place (each path then ends at the robot's finish step) until the budget, the
// iteration bound or `stop` (may be null). No finish step passes the step limit of `stop`.
// `first_half` (may be null; `stay` only): where the plan came from staging, its first half,
// first_half[i] from robot i's start to its holding cell, conflict free with every robot
// staying on its last cell.
ImproveReport improve_plan(const RoutingGraph& graph, const Instance& inst,
                           std::vector<std::vector<Cell>>& paths, const ImproveOptions& options = {},
                           const Termination* stop = nullptr,
                           const std::vector<std::vector<Cell>>* first_half = nullptr);

}  // namespace tracs
