// Staging for `stay` (our addition; the TRACS paper has no such stage): plan through a holding
// configuration instead of straight to the goals.
//
// Under `stay` on one-way aisles one cell wide, every parked robot walls its aisle; at high
// density the last robots find their goals behind other parked robots (warehouse-10-20-10-2-1,
// N = 1000: scheduler, safe parking and LaCAM all stall with 40-90 robots left). Leaving the
// goals is the easy direction: run backwards in time, a plan that empties the goals is a plan
// that fills them. So robot i gets a holding cell h_i in the open areas, in 2x2 blocks between
// free streets that stay strongly connected, and two ordinary problems are solved:
//   forward:  starts -> holding cells, on the routing graph;
//   backward: goals  -> holding cells, on the routing graph with every move reversed.
// The plan is the forward plan, then the backward plan played in reverse. Reversing time turns
// moves of the reversed graph into allowed moves and keeps vertex and swap conflicts away, so
// the joined plan is valid whenever both halves are. Its flowtime is higher than the direct
// attempts' where those succeed (every robot detours through a holding cell), so the planner
// tries it first only in a dense fleet (StagingOptions::first_density), else after the first
// scheduler run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/plan_status.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct StagingOptions {
  int period = 3;  // street lattice: one free row and column in every `period`
  // When the first scheduler run ends with more robots unfinished than this and the holding
  // cells can take every robot, staging follows at once, without that run's finishing search
  // (0: the search always runs). On warehouse-10-20-10-2-1, random-1..25 at N = 500 and 750,
  // the search finished no run it took over with more than 11 robots left (0 of 28), and it
  // spends about 1.3 s failing at N = 1000.
  std::size_t search_unfinished = 16;
  // Staging runs before the scheduler when the robots are at least this share of the free
  // cells and the holding cells fit them all (0: never first). Measured with a scratch driver
  // (scheduler first against staging alone, flowtime): warehouse-20-40-10-2-1 at 7.1% the scheduler's plans
  // are a quarter shorter (388,749 vs 518,757), at 8.9% it leaves robots and staging makes the plan either
  // way; on warehouse-10-20-10-2-1 at 8.8% staging is as good or better in 5 of 6 scens and 35-50 ms against
  // 170-1,055 ms; on the 81x125 preset at 9% as good in 2 of 3.
  double first_density = 0.085;
  // Staging also runs first, when the holding cells fit every robot, where each robot is
  // expected to meet at least this many other robots' goals on its way: the robots per free
  // cell times the mean Manhattan distance from start to goal (0: no such rule). Those goals
  // fill up while it drives, and on one-way aisles one cell wide a robot parked early walls
  // in the robots behind it, so on big maps the scheduler run fails well below first_density
  // and takes seconds to (generated presets, one or two seeds each, direct run / staged first):
  // 207x457 solved at 3.2% (7.4 goals), not at 4.0% (9.3); 307x927 solved at 1.8% (7.7), not
  // at 2.4% (10.5), and at 7.2% (31) the failed run took 21 of the 23.5 s; warehouse-20-40 at
  // N = 1000 (7.3) and warehouse-10-20 at N = 400 (5.8) are solved by the scheduler. Since the
  // repair of runs left a few robots short (unfinished_repair.hpp; session 31, from 8.5) the
  // scheduler's plans reach further: 207x457 at 2,000 robots (9.2 goals) 1.15x the lower bound
  // in 0.8 s against 1.48x staged in 0.17 s, at 2,560 (12.0) 1.19x in 1.7 s against 1.53x;
  // 307x927 at 3,500 (10.5) 1.10x in 3.7 s against 1.45x in 0.45 s, at 4,150 (12.50) 1.12x in
  // 4.7 s. At 2,700 on 207x457 (12.6) the run leaves too many robots and staging takes over
  // after 1 s.
  double first_crossings = 12.5;
  // ... in fleets of at least this many robots. In smaller ones the scheduler run is quick
  // and solves more: warehouse-20-40 at N = 1200-1700 (8.8-12.4 goals, random seeds 1-2), 5 of
  // 6 runs in 0.10-0.27 s with plans of 1.28-1.51x the lower bound, against 1.76-1.84x staged.
  std::size_t first_crossings_from = 2000;
  // Where staging went first by first_density alone and less than this share of the free cells
  // lies in one-cell corridors, the first scheduler run follows the staged plan, both get the
  // passes on a solved plan, and the one of lower flowtime is kept (0: never). The rules above
  // stand on one-cell aisles, where a robot parked on its goal walls in the aisle; in wider
  // ones robots pass it, and the scheduler's plans can be much shorter: warehouse-170-84-2
  // (two-cell aisles, 1% of its cells in one-cell corridors) at 10% of the free cells
  // 114,037-119,874 against 181,450-187,780 staged, at 15% 211,312-223,966 against
  // 297,556-306,914 (seeds 1-3). Not always: on a 70x26 warehouse of two-cell aisles (14%) at
  // 10% the staged plans are shorter (4,268-4,856 against 4,734-6,358), hence both. The
  // MovingAI warehouses and the presets have 43-52% and keep staging alone (and the 50 ms of
  // warehouse-10-20 at N = 1000). Under --improve the two are compared before its phase, and
  // the shorter goes to it with the staged plan's first half, from which the phase replans
  // first (keeping the shorter again): taking the scheduler's plan alone made 17 of the regular
  // stress plans with `--improve-iterations 50` longer (seed 935 7,371 -> 9,922), since the
  // replanned staged plan can be the shortest of the three.
  double compare_below = 0.2;
  // When the holding cells are fewer than the robots that need one, robots hold their own goal
  // instead, then spare cells hold robots, then robots hold their start, wherever blocking the
  // cell cuts no way the halves need (a start: the first half, which it sits out;
  // src/held_in_place.hpp). 207x457 and 307x927 at 20% need it.
  bool hold_in_place = true;
  // From this many robots staging may also go first (first_density) when robots hold in place
  // or the wide lattice is used (0: never). Below it, staging beyond the lattice comes after the
  // first scheduler run, its finishing search and prioritized planning, whose plans are shorter
  // where they finish (stress seeds 1-2,000, all stay runs under 600 robots: staged first, 244
  // of 1,011 stay plans were longer, flowtime +14% over them). Big fleets skip those attempts,
  // which stall there (207x457 at 20%: 2.2 s instead of 40 s).
  std::size_t first_beyond_lattice_from = 2000;
  // When the lattice has fewer cells than robots, one with a street column in every
  // `wide_period` instead (blocks 2 x (wide_period - 1)) is tried, and the one with more cells
  // kept (0: none). On 207x457: 8,432 cells instead of 7,752.
  int wide_period = 5;
};

struct StagingReport {
  bool used = false;  // the planner came to it
  PlanStatus status = PlanStatus::kSolved;
  std::size_t holding_cells = 0;                       // cells the lattice offers
  std::size_t held_goals = 0, held_starts = 0;         // robots holding in place instead
  std::int64_t forward_steps = 0, backward_steps = 0;  // the halves' makespans
  std::int64_t route_length = 0;                       // the halves' route moves, summed
  bool compressed = false;                             // plan_compression.hpp shortened the join
  // Robots the first scheduler run left when staging took over without its finishing search
  // (StagingOptions::search_unfinished); 0 when that search ran or the run finished.
  std::size_t took_over_from = 0;
  // Other robots' goals a robot is expected to pass (StagingOptions::first_crossings), set
  // when the planner weighed staging first.
  double goals_on_the_way = 0;
  // The first scheduler run after the staged plan (StagingOptions::compare_below): it ran,
  // its flowtime when it solved within its share of the time (-1 otherwise), and its plan
  // was the shorter one and was kept.
  bool compared = false;
  std::int64_t compared_flowtime = -1;
  bool replaced = false;
  double ms = 0;
};

// Cells whose 3x3 neighbourhood is free, except one row and one column in every `period`: the
// lattice offsets are the ones with the most such cells among those whose other free cells stay
// strongly connected under the graph's moves. Added to them, where that keeps the rest
// connected too: the middle cells of corridors exactly three wide (the cross aisles of the
// 207x457 and 307x927 presets), on the lattice's streets as well, wherever a lane change enters
// and leaves them. On 207x457 that takes the cells from 6,256 to 7,752 (15.6% of the free
// cells), on 307x927 from 19,830 to 20,294 (14.2%). Empty when no offset does.
// `period_x` (0: `period`) spaces the columns apart instead: 5 makes the blocks 2x4.
std::vector<Cell> holding_cells(const RoutingGraph& graph, int period, int period_x = 0);

// The same cells with every move turned round: c -> d here exactly when d -> c in `graph`.
RoutingGraph reversed_graph(const RoutingGraph& graph);

// One holding cell per robot. A robot whose goal is a holding cell keeps it; the others take
// the free one nearest to their goal (fewest moves h -> goal) among those their start reaches,
// the robot whose goal lies farthest from the lattice cells choosing first (ties in index
// order; src/staging.cpp). A cell near the goal keeps the second half short and the joined
// plan's arrivals early (warehouse-10-20-10-2-1 random-1..4 at N = 1000, a scratch build:
// flowtime 290,567-296,190 when the cost was moves(start -> h) + moves(h -> goal),
// 203,588-208,266 nearest to the goal). When the free cells are fewer than the robots that
// need one and `in_place` is set, robots first hold their own goal in robot order, then spare
// cells join the holding cells, then robots hold their start, until the rest fit
// (StagingOptions::hold_in_place); h_i is then the robot's goal or start, not a holding cell,
// or a spare cell. Empty when the cells cannot take every robot, a robot reaches none, or the
// deadline passed (polled per robot).
std::vector<Cell> assign_holding(const RoutingGraph& graph, const std::vector<Cell>& holding,
                                 const Instance& inst, const Termination& stop, bool in_place = false);

// forward[i] (start -> h_i) and backward[i] (goal -> h_i, on the reversed graph) joined into
// one timed path start -> goal: forward padded to its makespan, then backward reversed in time
// after padding it to its own; waits on the goal at the end are dropped.
std::vector<std::vector<Cell>> join_halves(const std::vector<std::vector<Cell>>& forward,
                                           const std::vector<std::vector<Cell>>& backward);

}  // namespace tracs
