// The bounded polish of stay plans (plan_polish.hpp): when it runs, what it gains on a plan the
// finishing search left long (and with its retry of smaller neighbourhoods), the replanning of a
// staged plan from its first half, and that it is the same plan every time. Every plan goes
// through the validator and check_plan.
#include <gtest/gtest.h>

#include "planner_test_util.hpp"
#include "tracs/plan_polish.hpp"
#include "tracs/planner.hpp"

namespace tracs {
namespace {

// Stress seed 1956 (tests/data/stress-1956.*): 24 robots on a 20x9 warehouse of one-way rings,
// with the stress run's rho, headway and k. The scheduler stalls with 4 robots short of their
// goals at step 372 and the finishing search brings them home, at 80x the lower bound.
struct Seed1956 {
  testutil::DataInstance data = testutil::data_instance("stress-1956.map", "stress-1956.scen", 24);
  PlanOptions options;
  Seed1956() {
    options.rho = 0.613;
    options.headway = 0;
    options.router.k = 2;
    options.time_limit_s = 120;
  }
  PlanResult solve_with(const PolishOptions& polish) {
    options.polish = polish;
    return solve(data.bg, data.inst, options);
  }
};

TEST(PlanPolish, ShortensThePlanTheFinishingSearchLeftLong) {
  Seed1956 s;
  const PlanResult raw = s.solve_with({0, 200});
  ASSERT_EQ(raw.status, PlanStatus::kSolved) << raw.message;
  testutil::expect_valid_plan(s.data.bg.graph, s.data.inst, raw.solution);
  EXPECT_TRUE(raw.metrics.finisher.used);
  EXPECT_FALSE(raw.metrics.polish.used);
  EXPECT_GT(raw.metrics.flowtime, 20 * raw.metrics.lower_bound);

  const PlanResult res = s.solve_with({});
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  testutil::expect_valid_plan(s.data.bg.graph, s.data.inst, res.solution);
  EXPECT_TRUE(res.metrics.validated);
  const ImproveReport& p = res.metrics.polish;
  EXPECT_TRUE(p.used);
  EXPECT_EQ(p.iterations, 200u);
  EXPECT_GT(p.accepted, 0u);
  EXPECT_EQ(p.flowtime_before, raw.metrics.flowtime);
  EXPECT_EQ(p.flowtime_after, res.metrics.flowtime);
  EXPECT_FALSE(p.replan.used);
  EXPECT_LT(res.metrics.flowtime, 3 * res.metrics.lower_bound);
  EXPECT_LT(res.metrics.makespan, raw.metrics.makespan / 4);

  // Bounded by iterations alone: the same plan again.
  const PlanResult again = s.solve_with({});
  EXPECT_EQ(again.solution.paths, res.solution.paths);
}

TEST(PlanPolish, RunsOnlyAboveItsFactorAndOnFleetsItsNeighbourhoodsCover) {
  Seed1956 s;
  // 80x the bound: above 50, not above 100.
  EXPECT_TRUE(s.solve_with({50, 200}).metrics.polish.used);
  EXPECT_FALSE(s.solve_with({100, 200}).metrics.polish.used);
  // 24 robots: covered twice by 6 neighbourhoods of 8, not by 5.
  s.options.improvement.neighborhood = 8;
  EXPECT_TRUE(s.solve_with({3, 6}).metrics.polish.used);
  EXPECT_FALSE(s.solve_with({3, 5}).metrics.polish.used);
  // --improve is the phase then, and the polish stays off.
  s.options.improve = true;
  s.options.improvement.time_s = 0;
  s.options.improvement.iterations = 10;
  const PlanResult improved = s.solve_with({});
  EXPECT_TRUE(improved.metrics.improve.used);
  EXPECT_FALSE(improved.metrics.polish.used);
}

TEST(PlanPolish, LeavesAPlanNearTheBoundAlone) {
  const BuiltGraph bg = build_routing_graph(testutil::small_warehouse());
  const Instance inst = random_instance(bg.graph.grid(), 10, 3);
  PlanOptions opt;
  opt.polish.above = 0;
  const PlanResult raw = solve(bg, inst, opt);
  ASSERT_EQ(raw.status, PlanStatus::kSolved) << raw.message;
  EXPECT_LT(raw.metrics.flowtime, 3 * raw.metrics.lower_bound);
  const PlanResult res = solve(bg, inst, PlanOptions{});
  EXPECT_FALSE(res.metrics.polish.used);
  EXPECT_EQ(res.solution.paths, raw.solution.paths);
}

// Stress seed 984 (tests/data/stress-984.*): 9 robots on a 29x4 ring with two shelf rows, with
// the stress run's rho, headway and k. The finishing search's plan is 64x the lower bound, and
// 200 neighbourhoods of 8 of its 9 robots keep none of their proposals; 200 more of 4 robots take
// it to 5.4x (measured: 6,208 -> 527, bound 97).
TEST(PlanPolish, RetriesAPlanStillLongWithSmallerNeighbourhoods) {
  const testutil::DataInstance d = testutil::data_instance("stress-984.map", "stress-984.scen", 9);
  PlanOptions opt;
  opt.rho = 0.1252;
  opt.headway = 2;
  opt.router.k = 2;
  opt.time_limit_s = 120;
  opt.tail.enabled = false;
  opt.polish.retry_neighborhood = 0;
  const PlanResult once = solve(d.bg, d.inst, opt);
  ASSERT_EQ(once.status, PlanStatus::kSolved) << once.message;
  testutil::expect_valid_plan(d.bg.graph, d.inst, once.solution);
  EXPECT_EQ(once.metrics.polish.iterations, 200u);
  EXPECT_EQ(once.metrics.polish.accepted, 0u);
  EXPECT_GT(once.metrics.flowtime, 50 * once.metrics.lower_bound);

  opt.polish.retry_neighborhood = 4;
  const PlanResult res = solve(d.bg, d.inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  testutil::expect_valid_plan(d.bg.graph, d.inst, res.solution);
  EXPECT_TRUE(res.metrics.validated);
  const ImproveReport& p = res.metrics.polish;
  EXPECT_EQ(p.iterations, 400u);
  EXPECT_GT(p.accepted, 0u);
  EXPECT_EQ(p.accepted, p.accepted_by[0] + p.accepted_by[1] + p.accepted_by[2]);
  EXPECT_EQ(p.flowtime_before, once.metrics.flowtime);
  EXPECT_EQ(p.flowtime_after, res.metrics.flowtime);
  EXPECT_EQ(p.trace.back().second, res.metrics.flowtime);
  EXPECT_LT(res.metrics.flowtime, 6 * res.metrics.lower_bound);
  EXPECT_EQ(solve(d.bg, d.inst, opt).solution.paths, res.solution.paths);

  // The retry follows the fleet rule with its own size: 8 neighbourhoods of 2 robots do not
  // cover 9 robots twice (18 > 16), 8 of 3 do (18 <= 24).
  opt.polish.iterations = 8;
  opt.polish.retry_neighborhood = 2;
  EXPECT_EQ(solve(d.bg, d.inst, opt).metrics.polish.iterations, 8u);
  opt.polish.retry_neighborhood = 3;
  EXPECT_EQ(solve(d.bg, d.inst, opt).metrics.polish.iterations, 16u);
}

// warehouse-10-20-10-2-1, random-1, N = 500 (robots x free cells 2,849,500, under the bound):
// staged first, then replanned from the staged plan's first half by default. Measured:
// 77,751 -> 57,451 (1.42x the lower bound of 40,358).
TEST(PlanPolish, ReplansAStagedPlanFromItsFirstHalf) {
  const testutil::DataInstance d =
      testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", 500);
  PlanOptions opt;
  opt.time_limit_s = 300;
  opt.polish.replan_up_to = 0;
  const PlanResult staged = solve(d.bg, d.inst, opt);
  ASSERT_EQ(staged.status, PlanStatus::kSolved) << staged.message;
  ASSERT_TRUE(staged.metrics.staging.used);
  EXPECT_FALSE(staged.metrics.polish.used);

  opt.polish = PolishOptions{};
  const PlanResult res = solve(d.bg, d.inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  testutil::expect_valid_plan(d.bg.graph, d.inst, res.solution);
  EXPECT_TRUE(res.metrics.validated);
  EXPECT_TRUE(res.metrics.staging.used);
  const ImproveReport& p = res.metrics.polish;
  EXPECT_TRUE(p.used);
  EXPECT_TRUE(p.replan.used);
  EXPECT_TRUE(p.replan.kept);
  EXPECT_EQ(p.iterations, 0u);  // 1.42x: no neighbourhoods after it
  EXPECT_EQ(p.replan.direct + p.replan.via_holding + p.replan.staged, d.inst.size());
  EXPECT_EQ(p.flowtime_before, staged.metrics.flowtime);
  EXPECT_EQ(p.flowtime_after, res.metrics.flowtime);
  EXPECT_EQ(p.replan.flowtime, res.metrics.flowtime);
  EXPECT_LT(res.metrics.flowtime * 100, staged.metrics.flowtime * 80);
  EXPECT_LT(res.metrics.flowtime * 2, res.metrics.lower_bound * 3);
  // No time share: the same plan again.
  EXPECT_EQ(solve(d.bg, d.inst, opt).solution.paths, res.solution.paths);
  // --improve replans itself (by its own rules), and the polish stays off.
  opt.improve = true;
  opt.improvement.time_s = 0;
  opt.improvement.iterations = 0;
  const PlanResult improved = solve(d.bg, d.inst, opt);
  EXPECT_TRUE(improved.metrics.improve.replan.used);
  EXPECT_FALSE(improved.metrics.polish.used);
}

TEST(PlanPolish, ReplansUpToItsBoundOfRobotsTimesFreeCells) {
  const Grid grid = testutil::grid_from({"....", ".@..", "...."});  // 11 free cells
  PolishOptions o;
  o.replan_up_to = 110;
  EXPECT_TRUE(polish_replans(o, grid, 10));
  EXPECT_FALSE(polish_replans(o, grid, 11));
  EXPECT_FALSE(polish_replans(o, grid, 0));
  o.replan_up_to = 0;
  EXPECT_FALSE(polish_replans(o, grid, 1));
}

// The bound is the sum of grid distances, not of Manhattan ones: a robot that must go round a
// wall (2 apart, 4 moves) has a plan of 7 steps within 2x its bound, though 7 > 2 x 2.
TEST(PlanPolish, ComparesWithTheGridDistancesAroundWalls) {
  const Grid grid = testutil::grid_from({"...", ".@.", "..."});
  Instance inst;
  inst.starts = {grid.cell({0, 1})};
  inst.goals = {grid.cell({2, 1})};
  EXPECT_FALSE(flowtime_above_bound(grid, inst, 7, 2.0, nullptr));
  EXPECT_FALSE(flowtime_above_bound(grid, inst, 8, 2.0, nullptr));
  EXPECT_TRUE(flowtime_above_bound(grid, inst, 9, 2.0, nullptr));
  EXPECT_FALSE(flowtime_above_bound(grid, inst, 3, 2.0, nullptr));  // under the Manhattan test
}

}  // namespace
}  // namespace tracs
