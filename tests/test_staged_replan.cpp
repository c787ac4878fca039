// Replanning a staged plan from its first half, the first step of plan improvement
// (ImproveOptions::replan_first_half, src/staged_replan.hpp): an exact small case, the order,
// input it must leave alone, its time share, and the dense fleet through the planner. Every
// plan goes through the validator and check_plan.
#include <gtest/gtest.h>

#include <vector>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/plan_improvement.hpp"
#include "tracs/planner.hpp"

namespace tracs {
namespace {

using testutil::at;
using Paths = std::vector<std::vector<Cell>>;

using testutil::open_graph;

using testutil::expect_valid_stay_paths;

ImproveOptions replan_only() {  // no time bound, no neighbourhood: the replanning alone
  ImproveOptions o;
  o.time_s = 0;
  o.iterations = 0;
  return o;
}

// Two rows of five, every move allowed.
struct TwoRows {
  Grid grid = testutil::grid_from({".....", "....."});
  RoutingGraph g = open_graph(grid);
  Cell a(int x) const { return at(grid, x, 0); }
  Cell b(int x) const { return at(grid, x, 1); }
  // Robot 0: (2,1) -> (2,0), holding its start through the first half. Robot 1: (0,0) ->
  // (4,0), first half down to its holding cell (0,1). The staged plan: robot 1 round by the
  // bottom row and back up (6 moves), robot 0 up once it has passed (5): flowtime 11.
  Paths first_half() const { return {{b(2)}, {a(0), b(0)}}; }
  Paths staged() const {
    return {{b(2), b(2), b(2), b(2), b(2), a(2)}, {a(0), b(0), b(1), a(1), a(2), a(3), a(4)}};
  }
};

TEST(StagedReplan, TheDeepestGoalGoesFirstStraightToIt) {
  // Depth is counted from the cells the first halves end on: robot 1's goal is 3 moves from
  // them, robot 0's 1, so robot 1 is replanned first and goes straight along the top row;
  // robot 0 then waits for it to pass (2,0) at step 2 and parks there at step 3. Robot 0
  // first (the robot order) would have parked at step 1 and sent robot 1 round by the bottom
  // row.
  const TwoRows m;
  Paths paths = m.staged();
  expect_valid_stay_paths(m.g, paths);
  const Paths first = m.first_half();
  const ImproveReport r =
      improve_plan(m.g, testutil::instance_of(paths), paths, replan_only(), nullptr, &first);
  EXPECT_TRUE(r.replan.used);
  EXPECT_TRUE(r.replan.kept);
  EXPECT_FALSE(r.replan.cut_short);
  EXPECT_EQ(r.replan.direct, 2U);
  EXPECT_EQ(r.replan.via_holding + r.replan.staged + r.replan.rounds, 0U);
  EXPECT_EQ(r.replan.flowtime, 4 + 3);
  EXPECT_EQ(r.flowtime_before, 6 + 5);
  EXPECT_EQ(r.flowtime_after, 7);
  EXPECT_EQ(paths[1], (std::vector<Cell>{m.a(0), m.a(1), m.a(2), m.a(3), m.a(4)}));
  ASSERT_EQ(paths[0].size(), 4U);
  EXPECT_EQ(paths[0].back(), m.a(2));
  expect_valid_stay_paths(m.g, paths);
  ASSERT_GE(r.trace.size(), 2U);  // the profile starts from the staged plan
  EXPECT_EQ(r.trace.front().second, 11);
}

TEST(StagedReplan, LeavesThePlanAloneWithAForeignFirstHalfOrWhenSwitchedOff) {
  const TwoRows m;
  const Paths staged = m.staged();
  const Instance inst = testutil::instance_of(staged);
  Paths paths = staged;
  // A first half that does not start where the robots do, or has a robot too few.
  const Paths wrong_start = {{m.b(2)}, {m.a(1), m.b(1)}};
  ImproveReport r = improve_plan(m.g, inst, paths, replan_only(), nullptr, &wrong_start);
  EXPECT_TRUE(r.replan.used);
  EXPECT_FALSE(r.replan.kept);
  EXPECT_EQ(paths, staged);
  const Paths one = {{m.b(2)}};
  r = improve_plan(m.g, inst, paths, replan_only(), nullptr, &one);
  EXPECT_FALSE(r.replan.kept);
  EXPECT_EQ(paths, staged);
  // Switched off, or no first half given: it does not run.
  ImproveOptions off = replan_only();
  off.replan_first_half = false;
  const Paths first = m.first_half();
  r = improve_plan(m.g, inst, paths, off, nullptr, &first);
  EXPECT_FALSE(r.replan.used);
  EXPECT_EQ(paths, staged);
  r = improve_plan(m.g, inst, paths, replan_only());
  EXPECT_FALSE(r.replan.used);
}

TEST(StagedReplan, GivesUpWithinItsShareOfTheTime) {
  // A budget far too short for it (its first guess at its time is past it, and the budget is
  // over before the first robot): the replanning does not begin, and the plan stays.
  const TwoRows m;
  Paths paths = m.staged();
  const Paths first = m.first_half();
  ImproveOptions o;
  o.time_s = 1e-9;
  const ImproveReport r = improve_plan(m.g, testutil::instance_of(paths), paths, o, nullptr, &first);
  EXPECT_TRUE(r.replan.used);
  EXPECT_TRUE(r.replan.cut_short);
  EXPECT_FALSE(r.replan.kept);
  EXPECT_EQ(paths, m.staged());
}

TEST(StagedReplan, ReplansTheStagedDenseFleetThroughThePlanner) {
  // warehouse-10-20-10-2-1, random-1, N = 1000: the staged plan (178,329) replanned from its
  // first half, with no neighbourhood after it. Measured: 130,927 (-26.6%); 987 robots
  // straight to their goals, 7 by way of their holding cell, 6 on their staged paths after one
  // round. So every way a robot can take is taken here; the plan is valid and the same again.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  const PlanResult& plain = fleet.plain;
  ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
  ASSERT_TRUE(plain.metrics.staging.used);
  PlanOptions opt = fleet.options;
  opt.improve = true;
  opt.improvement = replan_only();
  opt.improvement.replan_widen_after = 0;  // the fastest paths: with widening no robot needs its holding cell
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const ReplanReport& r = res.metrics.improve.replan;
  EXPECT_TRUE(r.used);
  EXPECT_TRUE(r.kept);
  EXPECT_EQ(r.direct + r.via_holding + r.staged, inst.size());
  EXPECT_GT(r.via_holding, 0U);
  EXPECT_GT(r.staged, 0U);
  EXPECT_GE(r.rounds, 1U);
  EXPECT_EQ(res.metrics.improve.flowtime_before, plain.metrics.flowtime);
  EXPECT_EQ(res.metrics.flowtime, r.flowtime);
  EXPECT_LT(res.metrics.flowtime * 100, plain.metrics.flowtime * 80);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths);
}

TEST(StagedReplan, ParallelSearchersGoOnFromTheReplanningsTables) {
  // The same fleet, then 40 neighbourhoods in rounds of two searchers. Both start from the
  // replanning's distance tables (the first from a copy); bounded by iterations the plan is
  // the same for a seed and a number of searchers, valid, and no longer than the replanned one.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  PlanOptions opt = fleet.options;
  opt.improve = true;
  opt.improvement = replan_only();
  opt.improvement.iterations = 40;
  opt.improvement.threads = 2;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const ImproveReport& r = res.metrics.improve;
  EXPECT_TRUE(r.replan.kept);
  EXPECT_EQ(r.iterations, 40U);
  EXPECT_LE(res.metrics.flowtime, r.replan.flowtime);
  EXPECT_EQ(res.metrics.flowtime, r.flowtime_after);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths);
}

}  // namespace
}  // namespace tracs
