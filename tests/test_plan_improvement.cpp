// Plan improvement by large neighbourhood search (plan_improvement.hpp): exact small plans, the
// stay rule at goals, bad input, and the planner's phase on the staged dense fleet. Every plan
// goes through the validator and check_plan.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/map_io.hpp"
#include "tracs/plan_improvement.hpp"
#include "tracs/planner.hpp"
#include "tracs/validator.hpp"

namespace tracs {
namespace {

using testutil::at;

using testutil::open_graph;

using testutil::instance_of;

using testutil::expect_valid_stay_paths;

ImproveOptions iterations(std::size_t n) {
  ImproveOptions o;
  o.time_s = 0;
  o.iterations = n;
  return o;
}

TEST(PlanImprovement, DropsNeedlessWaitsOfALoneRobot) {
  const Grid grid = testutil::grid_from({"....."});
  const RoutingGraph g = open_graph(grid);
  const auto c = [&](int x) { return at(grid, x, 0); };
  std::vector<std::vector<Cell>> paths = {{c(0), c(0), c(0), c(1), c(1), c(2), c(3), c(4)}};
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, iterations(4));
  EXPECT_EQ(r.flowtime_before, 7);
  EXPECT_EQ(r.flowtime_after, 4);
  EXPECT_EQ(r.accepted, 1U);  // then nothing better is left
  EXPECT_EQ(r.iterations, 4U);
  EXPECT_EQ(paths[0], (std::vector<Cell>{c(0), c(1), c(2), c(3), c(4)}));
  expect_valid_stay_paths(g, paths);
}

TEST(PlanImprovement, ARobotParksOnlyAfterTheLastRobotCrossingItsGoal) {
  // Two rows of five. Robot 0 drives along the top row; robot 1 starts under (2,0), its goal.
  // The optimum is 7: robot 0 straight on (4) and robot 1 up once it has passed (3), or robot 1
  // up at once (1) and robot 0 round it through the bottom row (6). Never 5 or 6.
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  std::vector<std::vector<Cell>> paths = {{a(0), a(1), a(2), a(3), a(4)},
                                          {b(2), b(2), b(2), b(2), b(2), b(2), b(2), a(2)}};
  expect_valid_stay_paths(g, paths);
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, iterations(20));
  EXPECT_EQ(r.flowtime_before, 4 + 7);
  EXPECT_EQ(r.flowtime_after, 7);
  expect_valid_stay_paths(g, paths);
}

TEST(PlanImprovement, KeepsToTheAllowedMoves) {
  // The top row allows east only, the bottom row west only, the ends both ways: robot 0 at
  // (3,0) must go round to (1,0) (east, down, west along the bottom, up, east: 6 moves), not
  // back two cells. Its plan waits first; the improved plan is the way round, on time.
  const Grid grid = testutil::grid_from({".....", "....."});
  std::vector<std::uint8_t> mask(10, 0);
  for (int x = 0; x < 5; ++x) {
    mask[static_cast<std::size_t>(at(grid, x, 0))] = x < 4 ? kEast : kSouth;
    mask[static_cast<std::size_t>(at(grid, x, 1))] = x > 0 ? kWest : kNorth;
  }
  const RoutingGraph g = RoutingGraph::from_moves(grid, std::move(mask));
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  std::vector<std::vector<Cell>> paths = {{a(3), a(3), a(3), a(4), b(4), b(3), b(2), b(1), b(0), a(0), a(1)}};
  expect_valid_stay_paths(g, paths);
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, iterations(3));
  EXPECT_EQ(r.flowtime_after, 8);
  EXPECT_EQ(paths[0], (std::vector<Cell>{a(3), a(4), b(4), b(3), b(2), b(1), b(0), a(0), a(1)}));
  expect_valid_stay_paths(g, paths);
}

TEST(PlanImprovement, LeavesAnUnsolvedOrForeignPlanAlone) {
  const Grid grid = testutil::grid_from({"....."});
  const RoutingGraph g = open_graph(grid);
  const auto c = [&](int x) { return at(grid, x, 0); };
  Instance inst;
  inst.starts = {c(0)};
  inst.goals = {c(4)};
  std::vector<std::vector<Cell>> paths = {{c(0), c(0), c(1)}};  // does not reach the goal
  const auto before = paths;
  const ImproveReport r = improve_plan(g, inst, paths, iterations(5));
  EXPECT_EQ(r.iterations, 0U);
  EXPECT_EQ(paths, before);
  paths = {{c(0), kNoCell}};
  EXPECT_EQ(improve_plan(g, inst, paths, iterations(5)).iterations, 0U);
  paths = {{c(0), 1000}};  // off the grid
  EXPECT_EQ(improve_plan(g, inst, paths, iterations(5)).iterations, 0U);
  paths = {};  // not one path per robot
  EXPECT_EQ(improve_plan(g, inst, paths, iterations(5)).iterations, 0U);
  // Neither a time budget nor an iteration bound: nothing runs.
  paths = {{c(0), c(0), c(1), c(2), c(3), c(4)}};
  EXPECT_EQ(improve_plan(g, inst, paths, iterations(0)).iterations, 0U);
  EXPECT_EQ(paths[0].size(), 6U);
}

TEST(PlanImprovement, StopsAtItsBudgetOrTheDeadline) {
  const Grid grid = testutil::grid_from({"....."});
  const RoutingGraph g = open_graph(grid);
  const auto c = [&](int x) { return at(grid, x, 0); };
  const std::vector<std::vector<Cell>> plan = {{c(0), c(0), c(1), c(2), c(3), c(4)}};
  std::vector<std::vector<Cell>> paths = plan;
  ImproveOptions budget;
  budget.time_s = 0.05;  // no iteration bound: the budget alone ends it
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, budget);
  EXPECT_GT(r.iterations, 1U);
  EXPECT_GE(r.ms, 50.0);
  EXPECT_FALSE(r.cut_short);
  EXPECT_EQ(r.flowtime_after, 4);
  // A deadline already passed: nothing runs and the plan is left alone.
  paths = plan;
  const Termination passed(1e-9, 0, Termination::Clock::now() - std::chrono::seconds(1));
  const ImproveReport late = improve_plan(g, instance_of(paths), paths, iterations(100), &passed);
  EXPECT_TRUE(late.cut_short);
  EXPECT_EQ(late.iterations, 0U);
  EXPECT_EQ(paths, plan);
}

TEST(PlanImprovement, KeepsNoFinishPastTheStepLimit) {
  // The only better plan for robot 1 needs robot 0 round the bottom row (finish 6); with a step
  // limit of 5 it may only wait less: the optimum within the limit is 4 + 3.
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  std::vector<std::vector<Cell>> paths = {{a(0), a(1), a(2), a(3), a(4)},
                                          {b(2), b(2), b(2), b(2), b(2), a(2)}};
  const Termination limit(0, 5);
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, iterations(20), &limit);
  EXPECT_EQ(r.flowtime_after, 7);
  EXPECT_EQ(paths[0].size(), 5U);  // robot 0 straight on, robot 1 up at step 3
  EXPECT_EQ(paths[1], (std::vector<Cell>{b(2), b(2), b(2), a(2)}));
  expect_valid_stay_paths(g, paths);
}

TEST(PlanImprovement, ShortensTheStagedPlanOfADenseFleet) {
  // warehouse-10-20-10-2-1, random-1, N = 1000: staging goes first (flowtime 178,329); a few
  // hundred neighbourhoods lower it, the plan stays valid and on the graph's moves, and a seed
  // bounded by iterations gives the same plan again.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  const PlanResult& plain = fleet.plain;
  PlanOptions opt = fleet.options;
  ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
  EXPECT_FALSE(plain.metrics.improve.used);
  opt.improve = true;
  opt.improvement = iterations(300);
  opt.improvement.replan_first_half = false;  // the neighbourhoods alone (test_staged_replan.cpp)
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const ImproveReport& r = res.metrics.improve;
  EXPECT_TRUE(r.used);
  EXPECT_EQ(r.iterations, 300U);
  EXPECT_GT(r.accepted, 0U);
  EXPECT_EQ(r.accepted, r.accepted_by[0] + r.accepted_by[1] + r.accepted_by[2]);
  // Both search bounds are tried, and both gain.
  EXPECT_GT(r.accepted_small_cap, 0U);
  EXPECT_LT(r.accepted_small_cap, r.accepted);
  EXPECT_FALSE(r.cut_short);
  EXPECT_EQ(r.flowtime_before, plain.metrics.flowtime);
  EXPECT_EQ(r.flowtime_after, res.metrics.flowtime);
  // The anytime profile runs from the plan before to the plan after, never back up.
  ASSERT_GE(r.trace.size(), 2U);
  EXPECT_EQ(r.trace.front().second, r.flowtime_before);
  EXPECT_EQ(r.trace.back().second, r.flowtime_after);
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    EXPECT_GE(r.trace[i].first, r.trace[i - 1].first);
    EXPECT_LE(r.trace[i].second, r.trace[i - 1].second);
  }
  EXPECT_LT(res.metrics.flowtime * 100, plain.metrics.flowtime * 95);  // measured: 162,848 (-8.7%)
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths);
  opt.improvement.seed = 1;  // another seed, another (valid) plan
  const PlanResult other = solve(bg, inst, opt);
  testutil::expect_valid_plan(bg.graph, inst, other.solution);
  EXPECT_NE(other.solution.paths, res.solution.paths);
}

TEST(PlanImprovement, ParallelRoundsKeepThePlanValidAndTheSameForASeed) {
  // Two searchers at once on the staged dense fleet: every round's gains are taken in only
  // where they still fit, so the plan stays valid; bounded by iterations, the same plan again.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  const PlanResult& plain = fleet.plain;
  ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
  PlanOptions opt = fleet.options;
  opt.improve = true;
  opt.improvement = iterations(300);
  opt.improvement.threads = 2;
  opt.improvement.replan_first_half = false;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const ImproveReport& r = res.metrics.improve;
  EXPECT_EQ(r.iterations, 300U);
  EXPECT_EQ(r.accepted, r.accepted_by[0] + r.accepted_by[1] + r.accepted_by[2]);
  EXPECT_EQ(r.flowtime_before, plain.metrics.flowtime);
  EXPECT_EQ(r.flowtime_after, res.metrics.flowtime);
  EXPECT_LT(res.metrics.flowtime * 100, plain.metrics.flowtime * 95);  // measured: 174,984 (-8.1%)
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths);
  // The rounds replan other neighbourhoods than the single searcher does.
  opt.improvement.threads = 1;
  EXPECT_NE(solve(bg, inst, opt).solution.paths, res.solution.paths);
}

TEST(PlanImprovement, ShortensAVanishPlanAndKeepsItValid) {
  // room-31-31-7 with 40% of its free cells as robots under `vanish`: the scheduler's plan, then
  // 200 neighbourhoods, with one searcher and with two. Replanned robots leave where they first
  // reach their goal (the validator's past_goal check) and nobody parks; the same plan again
  // for the seed. Without --improve a vanish plan gets no polish.
  const Grid grid = read_map(std::string(TRACS_TEST_DATA) + "/layouts/room-31-31-7.map");
  const BuiltGraph bg = build_routing_graph(grid);
  const Instance inst = random_instance(grid, grid.free_count() * 2 / 5, 1);
  PlanOptions opt;
  opt.variant = Variant::kVanish;
  const PlanResult plain = solve(bg, inst, opt);
  ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
  EXPECT_FALSE(plain.metrics.polish.used);
  opt.improve = true;
  opt.improvement = iterations(200);
  for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
    opt.improvement.threads = threads;
    const PlanResult res = solve(bg, inst, opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
    EXPECT_EQ(res.solution.variant, Variant::kVanish);
    const ImproveReport& r = res.metrics.improve;
    EXPECT_TRUE(r.used);
    EXPECT_EQ(r.flowtime_before, plain.metrics.flowtime);
    EXPECT_EQ(r.flowtime_after, res.metrics.flowtime);
    // Measured: 53,956 -> 50,635 with one searcher, 51,285 with two.
    EXPECT_LT(res.metrics.flowtime * 100, plain.metrics.flowtime * 97) << threads;
    testutil::expect_valid_plan(bg.graph, inst, res.solution);
    EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths) << threads;
  }
}

TEST(PlanImprovement, ParallelRoundsOnASmallPlanTakeOnlyGainsThatFit) {
  // Three robots through one corridor cell on a grid open in every direction, four searchers:
  // neighbourhoods of two overlap in every round, so most proposals must be cut down to
  // disjoint ones or refused; what is kept is valid and never worse.
  const Grid grid = testutil::grid_from({".....", ".....", "....."});
  const RoutingGraph g = open_graph(grid);
  std::vector<std::vector<Cell>> paths = {
      {at(grid, 0, 1), at(grid, 0, 1), at(grid, 0, 1), at(grid, 1, 1), at(grid, 2, 1), at(grid, 3, 1),
       at(grid, 4, 1)},
      {at(grid, 2, 0), at(grid, 2, 0), at(grid, 2, 0), at(grid, 2, 0), at(grid, 2, 0), at(grid, 2, 1),
       at(grid, 2, 2)},
      {at(grid, 4, 0), at(grid, 3, 0), at(grid, 3, 0), at(grid, 3, 0), at(grid, 3, 0), at(grid, 3, 0),
       at(grid, 4, 0)},
  };
  expect_valid_stay_paths(g, paths);
  ImproveOptions o = iterations(40);
  o.neighborhood = 2;
  o.threads = 4;
  const ImproveReport r = improve_plan(g, instance_of(paths), paths, o);
  EXPECT_EQ(r.iterations, 40U);
  EXPECT_EQ(r.flowtime_before, 6 + 6 + 6);
  EXPECT_EQ(r.flowtime_after, 4 + 2 + 0);  // every robot straight to its goal
  expect_valid_stay_paths(g, paths);
}

}  // namespace
}  // namespace tracs
