// LaCAM + PIBT over the routing graph (lacam.hpp, pibt.hpp, goal_distances.hpp), and the
// planner handing the scheduler's unfinished runs to it. Every plan goes through check_plan
// (conflicts, swaps, allowed moves, goal variant).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/goal_distances.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/instance.hpp"
#include "tracs/lacam.hpp"
#include "tracs/map_io.hpp"
#include "tracs/pibt.hpp"
#include "tracs/planner.hpp"
#include "tracs/rng.hpp"
#include "tracs/validator.hpp"
#include "trap_maps.hpp"

namespace tracs {
namespace {

using testutil::aisles;
using testutil::at;
using testutil::lane;
using testutil::lane_crossing;
using testutil::Ring;

LacamResult search(const RoutingGraph& g, const Instance& inst, Variant v, LacamOptions o = {},
                   const Termination& stop = Termination(30, 100000)) {
  o.variant = v;
  LacamResult res = lacam_solve(g, inst.starts, inst.goals, o, stop);
  if (res.status == PlanStatus::kSolved) {
    const Solution plan{v, res.paths};
    const bool complete = o.required.empty();  // a partial target leaves robots off their goals
    const auto errors = testutil::check_plan(g, inst, plan, complete);
    EXPECT_TRUE(errors.empty()) << errors.front();
    if (complete) {
      EXPECT_TRUE(validate_solution(g.grid(), inst, plan).valid);  // the check users run too
    }
  }
  return res;
}

TEST(GoalDistances, FollowTheOneWayRing) {
  Ring ring;
  const MoveTable moves(ring.graph);
  GoalDistances d(moves, {moves.id(ring.cells[0])});
  const std::size_t n = ring.cells.size();
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(d.get(0, moves.id(ring.cells[k])), (n - k) % n) << "cell " << k;
  }
}

TEST(GoalDistances, PenaltyPrefersTheWayRoundAnotherGoal) {
  // A 3x3 block, all moves allowed: from (0,1) to (2,1) the straight way runs over (1,1),
  // robot 1's goal; with a penalty the way round (three or four moves) is cheaper.
  const Grid grid = testutil::grid_from({"...", "...", "..."});
  const RoutingGraph g = RoutingGraph::from_moves(grid, std::vector<std::uint8_t>(9, kAllMoves));
  const MoveTable moves(g);
  const std::vector<std::int32_t> goals = {moves.id(at(grid, 2, 1)), moves.id(at(grid, 1, 1))};
  GoalDistances plain(moves, goals);
  GoalDistances penal(moves, goals, 5);
  EXPECT_EQ(plain.get(0, moves.id(at(grid, 0, 1))), 2u);
  EXPECT_EQ(penal.get(0, moves.id(at(grid, 0, 1))), 4u);  // (0,0) (1,0) (2,0) (2,1)
  EXPECT_EQ(penal.get(0, moves.id(at(grid, 1, 1))), 1u);  // leaving a goal costs nothing extra
}

TEST(GoalDistances, WholeTablesMatchTheLazyOnesWithinAndPastTheMemoryBound) {
  Ring ring;
  const MoveTable moves(ring.graph);
  const std::size_t n = ring.cells.size();
  std::vector<std::int32_t> goals;
  for (std::size_t k = 0; k < 3; ++k) goals.push_back(moves.id(ring.cells[2 * k]));
  GoalDistances lazy(moves, goals);
  GoalDistances whole(moves, goals);
  whole.set_memory_bound(whole.table_bytes());  // room for one table; the others use the scratch
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const std::span<const std::uint32_t> t = whole.table(i);
    ASSERT_EQ(t.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(t[static_cast<std::size_t>(moves.id(ring.cells[k]))], (n + 2 * i - k) % n) << i << " " << k;
      EXPECT_EQ(t[static_cast<std::size_t>(moves.id(ring.cells[k]))], lazy.get(i, moves.id(ring.cells[k])));
    }
    EXPECT_EQ(whole.bytes(), whole.table_bytes());  // only robot 0's table is kept
  }
  EXPECT_EQ(whole.table(0)[static_cast<std::size_t>(moves.id(ring.cells[1]))], n - 1);  // kept
  // A scratch table is the asked robot's, also when asked again in between.
  EXPECT_EQ(whole.table(2)[static_cast<std::size_t>(moves.id(ring.cells[5]))], n - 1);
  EXPECT_EQ(whole.table(1)[static_cast<std::size_t>(moves.id(ring.cells[3]))], n - 1);
  EXPECT_EQ(whole.table(1)[static_cast<std::size_t>(moves.id(ring.cells[2]))], 0u);
}

TEST(GoalDistances, LazyReadsMatchTheWholeTablesInAnyOrder) {
  // A 40x30 comb (1,200 cells, so a table's BFS stops and goes on many times): every row drives
  // west into column 0, which drives north. Each cell has one way to a goal, so a cell the BFS
  // lost on the way (stopping and going on) would read as unreachable. Cell (20,5) is walled:
  // the cells east of it reach no goal.
  const Grid grid = testutil::grid_from(std::vector<std::string>(30, std::string(40, '.')));
  std::vector<std::uint8_t> mask(grid.size(), kWest);
  for (int y = 0; y < 30; ++y) mask[at(grid, 0, y)] = kNorth;
  const RoutingGraph g = RoutingGraph::from_moves(grid, mask);
  const MoveTable moves(g);
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(moves.size()), 0);
  blocked[moves.id(at(grid, 20, 5))] = 1;
  const std::vector<std::int32_t> goals = {moves.id(at(grid, 0, 0)), moves.id(at(grid, 0, 10)),
                                           moves.id(at(grid, 0, 20)), moves.id(at(grid, 0, 29))};
  GoalDistances whole(moves, goals), lazy(moves, goals);
  whole.set_blocked(&blocked);
  lazy.set_blocked(&blocked);
  lazy.set_memory_bound(2 * lazy.table_bytes());  // robots 2 and 3 take turns in the scratch table
  Rng rng(7);
  for (int k = 0; k < 4000; ++k) {  // robots interleaved, cells in random order
    const std::size_t i = rng.below(goals.size());
    const auto v = static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(moves.size())));
    ASSERT_EQ(lazy.lazy(i).at(v), whole.table(i)[static_cast<std::size_t>(v)]) << i << " " << v;
  }
  EXPECT_EQ(lazy.bytes(), 2 * lazy.table_bytes());
  EXPECT_EQ(lazy.lazy(0).at(moves.id(at(grid, 39, 29))), 68u);
  EXPECT_EQ(lazy.lazy(0).at(moves.id(at(grid, 25, 5))), GoalDistances::kUnreachable);  // walled off
  EXPECT_EQ(lazy.lazy(1).at(moves.id(at(grid, 3, 4))), GoalDistances::kUnreachable);   // north of it
  // A table read lazily, then whole: the same as one made whole at once.
  const std::span<const std::uint32_t> t = lazy.table(1);
  const std::span<const std::uint32_t> w = whole.table(1);
  EXPECT_TRUE(std::equal(t.begin(), t.end(), w.begin(), w.end()));
}

TEST(GoalDistances, WholeTableWithAPenaltyAndAfterLazyQueries) {
  const Grid grid = testutil::grid_from({"...", "...", "..."});
  const RoutingGraph g = RoutingGraph::from_moves(grid, std::vector<std::uint8_t>(9, kAllMoves));
  const MoveTable moves(g);
  const std::vector<std::int32_t> goals = {moves.id(at(grid, 2, 1)), moves.id(at(grid, 1, 1))};
  GoalDistances penal(moves, goals, 5);
  EXPECT_EQ(penal.get(0, moves.id(at(grid, 1, 0))), 2u);  // a partly settled table first
  const std::span<const std::uint32_t> t = penal.table(0);
  EXPECT_EQ(t[static_cast<std::size_t>(moves.id(at(grid, 0, 1)))], 4u);
  EXPECT_EQ(t[static_cast<std::size_t>(moves.id(at(grid, 1, 1)))], 1u);
  GoalDistances plain(moves, goals);
  EXPECT_EQ(plain.get(1, moves.id(at(grid, 0, 0))), 2u);
  EXPECT_EQ(plain.table(1)[static_cast<std::size_t>(moves.id(at(grid, 2, 2)))], 2u);  // finished
}

// PIBT alone, one step at a time with fixed priorities (robot 0 first), for at most `steps`
// steps: the step at which every robot stands on its goal, or -1. The steps made go through
// check_plan (conflicts, allowed moves).
std::int64_t pibt_only(const RoutingGraph& g, const Instance& inst, bool swap, std::int64_t steps) {
  const MoveTable moves(g);
  std::vector<std::int32_t> goals, order;
  Config now;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    goals.push_back(moves.id(inst.goals[i]));
    now.push_back(moves.id(inst.starts[i]));
    order.push_back(static_cast<std::int32_t>(i));
  }
  GoalDistances dist(moves, goals);
  Pibt pibt(moves, dist, goals, Variant::kStay, 1, swap);
  Solution plan{Variant::kStay, std::vector<std::vector<Cell>>(inst.size())};
  for (std::size_t i = 0; i < inst.size(); ++i) plan.paths[i].push_back(inst.starts[i]);
  std::int64_t done = -1;
  Config next;
  for (std::int64_t t = 0; t < steps && done < 0; ++t) {
    if (now == Config(goals.begin(), goals.end())) {
      done = t;
      break;
    }
    EXPECT_TRUE(pibt.step(now, {}, order, next));
    now = next;
    for (std::size_t i = 0; i < inst.size(); ++i) plan.paths[i].push_back(moves.cell(now[i]));
  }
  const auto errors = testutil::check_plan(g, inst, plan, done >= 0);
  EXPECT_TRUE(errors.empty()) << errors.front();
  return done;
}

TEST(Pibt, SwapLetsTwoRobotsPassInADeadEndCorridor) {
  // A two-way dead-end corridor (x = 3..6 on the middle row) off a small open area. Robot 0,
  // first in priority, stands at its mouth with its goal at the far end; robot 1 stands in
  // front of it with its goal outside. Without the swap rule robot 0 pushes robot 1 to the end
  // and both stay there for ever; with it robot 0 backs out, pulls robot 1 along and lets it
  // pass in the open area.
  const Grid grid = testutil::grid_from({"...@@@@", ".......", "...@@@@"});
  std::vector<std::uint8_t> mv(grid.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d != kNoCell && grid.is_free(d)) mv[c] |= m;
    }
  }
  const RoutingGraph g = RoutingGraph::from_moves(grid, mv);
  Instance inst;
  inst.starts = {at(grid, 3, 1), at(grid, 4, 1)};
  inst.goals = {at(grid, 6, 1), at(grid, 0, 1)};
  EXPECT_EQ(pibt_only(g, inst, false, 200), -1);
  const std::int64_t t = pibt_only(g, inst, true, 200);
  EXPECT_GE(t, 5);  // robot 1 needs 4 moves, robot 0 three and the detour round robot 1
  EXPECT_LE(t, 12);
}

// LaCAM asks PIBT for the step after configurations in any order, and PIBT keeps the cells on
// the robots' ways to their goals counted from one call to the next. Whatever came before, a
// step gives what a fresh PIBT gives from that configuration: 400 robots on
// warehouse-10-20-10-2-1, 80 configurations of one PIBT run visited again in a shuffled order.
TEST(Pibt, AStepDoesNotDependOnTheStepsBeforeIt) {
  const auto data =
      testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", 400);
  const MoveTable moves(data.bg.graph);
  std::vector<std::int32_t> goals = moves.ids(data.inst.goals), order(goals.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  GoalDistances dist(moves, goals, 16);
  Pibt pibt(moves, dist, goals, Variant::kStay, 7);
  std::vector<Config> seen{moves.ids(data.inst.starts)};
  Config next;
  for (int t = 0; t < 80; ++t) {
    ASSERT_TRUE(pibt.step(seen.back(), {}, order, next));
    seen.push_back(next);
  }
  Rng rng(3);
  for (std::size_t k = seen.size() - 1; k > 0; --k) std::swap(seen[k], seen[rng.below(k + 1)]);
  std::size_t at_goal_next_to = 0;  // steps where some robot stands next to its goal
  for (const Config& from : seen) {
    Pibt fresh(moves, dist, goals, Variant::kStay, 7);  // distances are exact whoever asked first
    Config expected;
    const bool ok = fresh.step(from, {}, order, expected);
    ASSERT_EQ(pibt.step(from, {}, order, next), ok);
    EXPECT_EQ(next, expected);
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const auto out = moves.out(from[i]);
      at_goal_next_to += std::find(out.begin(), out.end(), goals[i]) != out.end();
    }
  }
  EXPECT_GT(at_goal_next_to, 0u);  // the demand rule had cases to decide
}

TEST(Lacam, SingleRobotDrivesRoundTheRing) {
  Ring ring;
  Instance inst;
  inst.starts = {ring.cells[0]};
  inst.goals = {ring.cells[10]};
  const LacamResult res = search(ring.graph, inst, Variant::kStay);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const std::vector<Cell> expected(ring.cells.begin(), ring.cells.begin() + 11);
  EXPECT_EQ(res.paths[0], expected);
}

TEST(Lacam, FullRingRotatesInThreeSteps) {
  Ring ring;
  const Instance inst = testutil::ring_shift(ring, 3);
  const std::size_t n = ring.cells.size();
  for (Variant v : {Variant::kStay, Variant::kVanish}) {
    const LacamResult res = search(ring.graph, inst, v);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << to_string(v) << ": " << res.message;
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(res.paths[i].size(), 4u) << "robot " << i;
  }
}

TEST(Lacam, PartialTargetEndsWhenOneMoreRobotIsHome) {
  // Robot 0 needs 2 moves, robot 1 needs 8: with robot 0 required and one more robot asked
  // for, the search ends when both are home; with nobody required and one asked for, at step 2.
  Ring ring;
  Instance inst;
  inst.starts = {ring.cells[0], ring.cells[4]};
  inst.goals = {ring.cells[2], ring.cells[0]};
  LacamOptions o;
  o.required = {0, 0};
  o.extra = 1;
  const LacamResult first = search(ring.graph, inst, Variant::kStay, o);
  ASSERT_EQ(first.status, PlanStatus::kSolved) << first.message;
  EXPECT_EQ(first.paths[0].size(), 3u);
  EXPECT_EQ(first.paths[0].back(), inst.goals[0]);
  EXPECT_NE(first.paths[1].back(), inst.goals[1]);
  o.required = {1, 0};
  const LacamResult both = search(ring.graph, inst, Variant::kStay, o);
  ASSERT_EQ(both.status, PlanStatus::kSolved) << both.message;
  EXPECT_EQ(both.paths[1].back(), inst.goals[1]);
  EXPECT_EQ(both.paths[0].back(), inst.goals[0]);
}

TEST(Lacam, ExhaustsTheConfigurationsWhenNoPlanExists) {
  const Grid grid = testutil::grid_from({"..."});
  const RoutingGraph g = RoutingGraph::from_moves(grid, std::vector<std::uint8_t>(3, kEast | kWest));
  Instance inst;
  inst.starts = {at(grid, 0, 0), at(grid, 2, 0)};
  inst.goals = {at(grid, 2, 0), at(grid, 0, 0)};
  const LacamResult res = search(g, inst, Variant::kStay);
  EXPECT_EQ(res.status, PlanStatus::kNoRoute);
  EXPECT_NE(res.message.find("no configuration sequence"), std::string::npos) << res.message;
  EXPECT_LE(res.stats.nodes, 6u);  // two robots on three cells
}

TEST(Lacam, AllGoalsInOneAisleBothVariants) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = testutil::goals_in_one_aisle(grid);
  for (Variant v : {Variant::kStay, Variant::kVanish}) {
    const LacamResult res = search(g, inst, v);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << to_string(v) << ": " << res.message;
  }
}

// A perfect maze (tests/data/layouts/maze-17-17-1: a tree of one-cell corridors, every one
// two-way; scripts/make-layout-maps' maze(8, 1, 1)) with 6 robots. Depth first alone, the
// search follows PIBT round the same circles and keeps its 20,000 configurations without a
// plan; going on from the start now and then when a successor is known
// (LacamOptions::restart, as LaCAM3 does) it finds one.
TEST(Lacam, RestartsSolveATreeMazeTheDepthFirstSearchDoesNot) {
  const Grid grid = read_map(std::string(TRACS_TEST_DATA) + "/layouts/maze-17-17-1.map");
  const BuiltGraph bg = build_routing_graph(grid);
  const Instance inst = random_instance(grid, 6, 3);
  LacamOptions o;
  o.restart = 0;
  const LacamResult plain = search(bg.graph, inst, Variant::kStay, o);
  EXPECT_EQ(plain.status, PlanStatus::kNoProgress) << plain.message;
  EXPECT_EQ(plain.stats.nodes, o.max_nodes);
  o.restart = LacamOptions{}.restart;
  ASSERT_GT(o.restart, 0);
  const LacamResult restarted = search(bg.graph, inst, Variant::kStay, o);
  ASSERT_EQ(restarted.status, PlanStatus::kSolved) << restarted.message;
  EXPECT_LT(restarted.stats.nodes, o.max_nodes);
  EXPECT_EQ(restarted.paths, search(bg.graph, inst, Variant::kStay, o).paths);  // seeded
}

TEST(Lacam, SameSeedSamePlan) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = random_instance(grid, 8, 7);
  LacamOptions o;
  o.seed = 3;
  const LacamResult a = search(g, inst, Variant::kStay, o);
  const LacamResult b = search(g, inst, Variant::kStay, o);
  ASSERT_EQ(a.status, PlanStatus::kSolved) << a.message;
  EXPECT_EQ(a.paths, b.paths);
}

TEST(Lacam, LimitsEndTheSearchWithAStatus) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = random_instance(grid, 20, 7);
  LacamOptions few;
  few.max_nodes = 2;
  const LacamResult nodes = search(g, inst, Variant::kStay, few);
  EXPECT_EQ(nodes.status, PlanStatus::kNoProgress);
  EXPECT_NE(nodes.message.find("2 nodes"), std::string::npos) << nodes.message;

  LacamOptions tiny;
  tiny.max_memory_mb = 0;  // not even one distance table fits
  const LacamResult memory = search(g, inst, Variant::kStay, tiny);
  EXPECT_EQ(memory.status, PlanStatus::kNoProgress);
  EXPECT_NE(memory.message.find("distance tables"), std::string::npos) << memory.message;

  Ring ring;
  Instance far;
  far.starts = {ring.cells[0]};
  far.goals = {ring.cells[10]};
  const LacamResult steps = search(ring.graph, far, Variant::kStay, {}, Termination(0, 5));
  EXPECT_EQ(steps.status, PlanStatus::kStepLimit) << steps.message;

  const Termination passed(1e-6, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const LacamResult late = search(g, inst, Variant::kStay, {}, passed);
  EXPECT_EQ(late.status, PlanStatus::kTimeLimit) << late.message;
}

// The issue-4 traps under stay, through the whole planner: scheduler first, the search for
// whatever it leaves.
PlanResult plan(const RoutingGraph& g, const Instance& inst, PlanOptions o = {}) {
  o.time_limit_s = 30;
  PlanResult res = solve(g, inst, o);
  const auto errors = testutil::check_plan(g, inst, res.solution, res.status == PlanStatus::kSolved);
  EXPECT_TRUE(errors.empty()) << errors.front();
  if (res.status == PlanStatus::kSolved) {
    EXPECT_TRUE(res.metrics.validated);
    EXPECT_EQ(res.metrics.success_rate, 1.0);
  }
  return res;
}

TEST(PlannerTraps, TwoWayLaneEnteredFromBothEndsStay) {
  Grid grid;
  const RoutingGraph g = lane(grid);
  const PlanResult res = plan(g, lane_crossing(grid));
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  EXPECT_TRUE(res.metrics.finisher.used);  // the scheduler alone stops (EdgeSchedulerTraps)
  EXPECT_GT(res.metrics.finisher.unfinished, 0u);

  PlanOptions alone;
  alone.finish_with_search = false;
  const PlanResult without = plan(g, lane_crossing(grid), alone);
  EXPECT_EQ(without.status, PlanStatus::kNoProgress);
  EXPECT_FALSE(without.metrics.finisher.used);
}

TEST(PlannerTraps, ParkedRobotInOneWayAisleAllGoalsInOneAisleFullRing) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  EXPECT_EQ(plan(g, testutil::parked_in_aisle(grid)).status, PlanStatus::kSolved);
  EXPECT_EQ(plan(g, testutil::goals_in_one_aisle(grid)).status, PlanStatus::kSolved);
  Ring ring;
  EXPECT_EQ(plan(ring.graph, testutil::ring_shift(ring, 3)).status, PlanStatus::kSolved);
}

TEST(PlannerTraps, ProvesThatAOneWayRingCannotReorderRobots) {
  // On a one-way ring robots keep their cyclic order; these goals ask for another one. The
  // scheduler stops, the search sees every configuration from there, then from the start.
  Ring ring;
  Instance inst;
  inst.starts = {ring.cells[0], ring.cells[1], ring.cells[2]};
  inst.goals = {ring.cells[1], ring.cells[0], ring.cells[5]};
  const PlanResult res = plan(ring.graph, inst);
  EXPECT_EQ(res.status, PlanStatus::kNoRoute) << res.message;
  EXPECT_NE(res.message.find("no plan exists"), std::string::npos) << res.message;
  EXPECT_EQ(res.metrics.attempts, 1);  // no scheduler retries once the space is known closed
}

}  // namespace
}  // namespace tracs
