// Plan reordering (plan_reordering.hpp): exact small plans, the stay rule, and the planner's
// pass on a staged plan. Every plan goes through the validator and check_plan.
#include <gtest/gtest.h>

#include <vector>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/plan_compression.hpp"
#include "tracs/plan_reordering.hpp"
#include "tracs/planner.hpp"
#include "tracs/validator.hpp"

namespace tracs {
namespace {

using testutil::at;

// Two rows of five free cells. Robot 0 drives along the top row from (0,0) to (4,0); robot 1
// starts below (2,0) and goes up, one cell east along the top row and down to its goal.
struct Overtake {
  Grid grid = testutil::grid_from({".....", "....."});
  Cell a(int x) const { return at(grid, x, 0); }
  Cell b(int x) const { return at(grid, x, 1); }
};

void expect_valid(const Grid& grid, const std::vector<std::vector<Cell>>& paths) {
  const ValidationReport report =
      validate_solution(grid, testutil::instance_of(paths), testutil::stay_solution(paths));
  EXPECT_TRUE(report.valid) << (report.violations.empty() ? "" : report.violations.front().describe());
}

TEST(PlanReordering, AReadyRobotPassesAheadOfOneStillComing) {
  const Overtake m;
  // In the plan robot 1 waits until robot 0 has passed (2,0) and (3,0).
  const std::vector<std::vector<Cell>> plan = {
      {m.a(0), m.a(1), m.a(2), m.a(3), m.a(4)},
      {m.b(2), m.b(2), m.b(2), m.b(2), m.b(2), m.a(2), m.a(3), m.b(3)}};
  expect_valid(m.grid, plan);
  // Compression keeps that order: robot 1 follows robot 0 (finish steps 4 and 5).
  std::vector<std::vector<Cell>> compressed = plan;
  ASSERT_TRUE(compress_plan(compressed));
  EXPECT_EQ(compressed[1], (std::vector<Cell>{m.b(2), m.b(2), m.b(2), m.a(2), m.a(3), m.b(3)}));
  // Reordering lets robot 1 go first through both shared cells; robot 0 follows it without
  // losing a step (finish steps 4 and 3).
  std::vector<std::vector<Cell>> paths = plan;
  const ReorderReport report = reorder_plan(paths);
  ASSERT_TRUE(report.improved);
  EXPECT_EQ(report.switches, 2U);
  EXPECT_EQ(report.flowtime_before, 4 + 7);
  EXPECT_EQ(report.flowtime_after, 4 + 3);
  EXPECT_EQ(paths[0], plan[0]);
  EXPECT_EQ(paths[1], (std::vector<Cell>{m.b(2), m.a(2), m.a(3), m.b(3)}));
  expect_valid(m.grid, paths);
}

TEST(PlanReordering, ARingThatTurnsInOneStepMovesAsOneAndTheRestStillSwitch) {
  // The overtake above in rows 0-1, and four robots in a 2x2 ring in rows 2-3 that wait three
  // steps and then all turn one cell clockwise in one step. The ring's waits form a cycle
  // within that step; the order treats it as one unit, so the overtake still switches.
  const Grid grid = testutil::grid_from({".....", ".....", ".....", "....."});
  const auto c = [&](int x, int y) { return at(grid, x, y); };
  const std::vector<Cell> ring = {c(0, 2), c(1, 2), c(1, 3), c(0, 3)};
  std::vector<std::vector<Cell>> plan = {
      {c(0, 0), c(1, 0), c(2, 0), c(3, 0), c(4, 0)},
      {c(2, 1), c(2, 1), c(2, 1), c(2, 1), c(2, 1), c(2, 0), c(3, 0), c(3, 1)}};
  for (std::size_t k = 0; k < 4; ++k) plan.push_back({ring[k], ring[k], ring[k], ring[(k + 1) % 4]});
  expect_valid(grid, plan);
  std::vector<std::vector<Cell>> paths = plan;
  const ReorderReport report = reorder_plan(paths);
  ASSERT_TRUE(report.improved);
  EXPECT_EQ(report.switches, 2U);
  EXPECT_EQ(report.flowtime_before, 4 + 7 + 4 * 3);
  EXPECT_EQ(report.flowtime_after, 4 + 3 + 4 * 1);  // the ring turns at once
  EXPECT_EQ(paths[1], (std::vector<Cell>{c(2, 1), c(2, 0), c(3, 0), c(3, 1)}));
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(paths[2 + k], (std::vector<Cell>{ring[k], ring[(k + 1) % 4]}));
  expect_valid(grid, paths);
}

TEST(PlanReordering, KeepsNoPlanLongerThanTheStepLimit) {
  const Overtake m;
  const std::vector<std::vector<Cell>> plan = {
      {m.a(0), m.a(1), m.a(2), m.a(3), m.a(4)},
      {m.b(2), m.b(2), m.b(2), m.b(2), m.b(2), m.a(2), m.a(3), m.b(3)}};
  std::vector<std::vector<Cell>> paths = plan;
  const Termination limit(0, 3);  // no deadline; the reordered plan takes 4 steps
  EXPECT_FALSE(reorder_plan(paths, {}, &limit).improved);
  EXPECT_EQ(paths, plan);
  const Termination enough(0, 4);
  EXPECT_TRUE(reorder_plan(paths, {}, &enough).improved);
}

TEST(PlanReordering, NeverPutsARobotThatParksAheadOfOneThatMustPass) {
  const Overtake m;
  // Robot 1's goal is (2,0), on robot 0's way: robot 1 may only park there after robot 0 has
  // passed, so the order stays and the plan is only compressed.
  const std::vector<std::vector<Cell>> plan = {{m.a(0), m.a(1), m.a(2), m.a(3), m.a(4)},
                                               {m.b(2), m.b(2), m.b(2), m.b(2), m.a(2)}};
  expect_valid(m.grid, plan);
  std::vector<std::vector<Cell>> paths = plan;
  const ReorderReport report = reorder_plan(paths);
  EXPECT_EQ(report.switches, 0U);
  EXPECT_TRUE(report.improved);  // by compression alone: robot 1 parks at step 3, not 4
  EXPECT_EQ(paths[1], (std::vector<Cell>{m.b(2), m.b(2), m.b(2), m.a(2)}));
  expect_valid(m.grid, paths);
}

TEST(PlanReordering, LeavesAPlanThatCannotImproveAlone) {
  const Overtake m;
  const std::vector<std::vector<Cell>> plan = {{m.a(0), m.a(1), m.a(2)}, {m.b(4), m.b(3)}};
  std::vector<std::vector<Cell>> paths = plan;
  const ReorderReport report = reorder_plan(paths);
  EXPECT_FALSE(report.improved);
  EXPECT_EQ(report.flowtime_before, 3);
  EXPECT_EQ(paths, plan);
  // With a budget of 0 the pass is off: the plan is left as it is.
  EXPECT_FALSE(reorder_plan(paths, ReorderOptions{.check_budget = 0}).improved);
}

TEST(PlanReordering, ShortensTheStagedPlanOfADenseFleet) {
  // warehouse-10-20-10-2-1, random-1, N = 1000: staging goes first; the pass lowers the flowtime
  // and the plan stays valid and on the graph's moves.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  const PlanResult& plain = fleet.plain;
  PlanOptions opt = fleet.options;
  ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
  EXPECT_FALSE(plain.metrics.reorder.used);
  opt.reorder = true;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  ASSERT_TRUE(res.metrics.staging.used);
  const ReorderReport& r = res.metrics.reorder;
  EXPECT_TRUE(r.used);
  EXPECT_TRUE(r.improved);
  EXPECT_FALSE(r.cut_short);
  EXPECT_EQ(r.flowtime_before, plain.metrics.flowtime);
  EXPECT_EQ(r.flowtime_after, res.metrics.flowtime);
  // Measured: 178,329 -> 174,776 (-2.0%; before session 20's choosing order 190,412 -> 182,348).
  EXPECT_LT(res.metrics.flowtime * 100, plain.metrics.flowtime * 99);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  // Deterministic: the same plan again.
  EXPECT_EQ(solve(bg, inst, opt).solution.paths, res.solution.paths);
}

}  // namespace
}  // namespace tracs
