// The repair of a `stay` run left a few robots short (unfinished_repair.hpp): exact small runs
// planned alone and with the robot parked in the way, a run it cannot repair (or whose deadline
// has passed) left as it was, and the planner's use of it on warehouse-20-40-10-2-1. Every plan
// goes through the validator.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/planner.hpp"
#include "tracs/unfinished_repair.hpp"

namespace tracs {
namespace {

using testutil::at;
using testutil::open_graph;

// A run the scheduler stopped: `paths` as executed (robots short end where they stood).
ScheduleResult stopped_run(const Instance& inst, const std::vector<std::vector<Cell>>& paths) {
  ScheduleResult r;
  r.status = PlanStatus::kNoProgress;
  r.message = "no_progress: test";
  r.solution.variant = Variant::kStay;
  r.solution.paths = paths;
  r.finish.assign(inst.size(), -1);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (paths[i].back() == inst.goals[i]) r.finish[i] = static_cast<std::int64_t>(paths[i].size()) - 1;
  }
  return r;
}

Instance two_robots(Cell s0, Cell g0, Cell s1, Cell g1) {
  Instance inst;
  inst.starts = {s0, s1};
  inst.goals = {g0, g1};
  return inst;
}

TEST(UnfinishedRepair, PlansARobotShortAloneWhenItsWayIsClear) {
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  const Instance inst = two_robots(b(4), b(2), a(0), a(4));
  ScheduleResult run = stopped_run(inst, {{b(4), b(3), b(2)}, {a(0), a(0), a(0)}});
  RepairReport report;
  ASSERT_TRUE(repair_unfinished(g, inst, RepairOptions{}, Termination(0, 0), run, report));
  EXPECT_EQ(run.status, PlanStatus::kSolved);
  EXPECT_TRUE(run.message.empty());
  EXPECT_EQ(run.solution.paths[0], (std::vector<Cell>{b(4), b(3), b(2)}));
  EXPECT_EQ(run.solution.paths[1], (std::vector<Cell>{a(0), a(1), a(2), a(3), a(4)}));
  EXPECT_EQ(run.finish, (std::vector<std::int64_t>{2, 4}));
  EXPECT_TRUE(report.used);
  EXPECT_TRUE(report.solved);
  EXPECT_EQ(report.unfinished, 1U);
  EXPECT_EQ(report.direct, 1U);
  EXPECT_EQ(report.grouped, 0U);
  testutil::expect_valid_plan(g, inst, run.solution);
}

// A corridor over a two-cell dead end. Robot 0 parked at the dead end's mouth (step 2) walls
// in robot 1's goal at its bottom: alone robot 1 cannot get there; planned first, with robot 0
// after it, both arrive at step 4.
struct Pocket {
  Grid grid = testutil::grid_from({".....", "@@.@@", "@@.@@"});
  RoutingGraph g = open_graph(grid);
  Cell a(int x) const { return at(grid, x, 0); }
  Cell mouth() const { return at(grid, 2, 1); }
  Cell bottom() const { return at(grid, 2, 2); }
  Instance inst = two_robots(a(3), mouth(), a(0), bottom());
  std::vector<std::vector<Cell>> executed = {{a(3), a(2), mouth()}, {a(0), a(1)}};
};

TEST(UnfinishedRepair, ReplansTheRobotParkedInTheWay) {
  const Pocket p;
  testutil::expect_valid_stay_paths(p.g, p.executed);  // as a plan of its own ends
  ScheduleResult run = stopped_run(p.inst, p.executed);
  RepairReport report;
  ASSERT_TRUE(repair_unfinished(p.g, p.inst, RepairOptions{}, Termination(0, 0), run, report));
  EXPECT_EQ(run.solution.paths[1], (std::vector<Cell>{p.a(0), p.a(1), p.a(2), p.mouth(), p.bottom()}));
  EXPECT_EQ(run.finish, (std::vector<std::int64_t>{4, 4}));
  EXPECT_EQ(report.unfinished, 1U);
  EXPECT_EQ(report.direct, 0U);
  EXPECT_EQ(report.grouped, 1U);
  EXPECT_EQ(report.moved, 1U);
  testutil::expect_valid_plan(p.g, p.inst, run.solution);
}

TEST(UnfinishedRepair, LeavesARunItCannotRepairAsItWas) {
  const Pocket p;
  const ScheduleResult given = stopped_run(p.inst, p.executed);
  ScheduleResult run = given;
  RepairOptions alone;
  alone.group = 0;  // robot 0 stays parked in the way
  RepairReport report;
  EXPECT_FALSE(repair_unfinished(p.g, p.inst, alone, Termination(0, 0), run, report));
  EXPECT_EQ(run.status, PlanStatus::kNoProgress);
  EXPECT_EQ(run.message, given.message);
  EXPECT_EQ(run.solution.paths, given.solution.paths);
  EXPECT_EQ(run.finish, given.finish);
  EXPECT_TRUE(report.used);
  EXPECT_FALSE(report.solved);
  EXPECT_EQ(report.unfinished, 1U);
}

TEST(UnfinishedRepair, APassedDeadlineLeavesTheRunAsItWas) {
  const Pocket p;
  const ScheduleResult given = stopped_run(p.inst, p.executed);
  ScheduleResult run = given;
  const Termination passed(0.001, 0, std::chrono::steady_clock::now() - std::chrono::seconds(1));
  RepairReport report;
  EXPECT_FALSE(repair_unfinished(p.g, p.inst, RepairOptions{}, passed, run, report));
  EXPECT_EQ(run.status, PlanStatus::kNoProgress);
  EXPECT_EQ(run.solution.paths, given.solution.paths);
  EXPECT_FALSE(report.solved);
}

// warehouse-20-40-10-2-1, random-1, N = 1000 (4.4% of the free cells): the scheduler leaves a
// few robots short; the repair brings them home, and the search does not run. Without it, or
// above its density bound, the search finishes them.
TEST(UnfinishedRepair, ThePlannerRepairsWhatTheSchedulerLeavesShort) {
  const auto data =
      testutil::data_instance("warehouse-20-40-10-2-1.map", "warehouse-20-40-10-2-1-random-1.scen", 1000);
  const PlanResult res = solve(data.bg, data.inst, PlanOptions{});
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const RepairReport& r = res.metrics.repair;
  EXPECT_TRUE(r.used);
  EXPECT_TRUE(r.solved);
  EXPECT_GE(r.unfinished, 1U);
  EXPECT_EQ(r.direct + r.grouped, r.unfinished);
  EXPECT_FALSE(res.metrics.finisher.used);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(data.bg.graph, data.inst, res.solution);
  for (const bool off : {true, false}) {
    PlanOptions o;
    if (off) {
      o.repair.up_to = 0;
    } else {
      o.repair.max_density = 0.01;
    }
    const PlanResult searched = solve(data.bg, data.inst, o);
    ASSERT_EQ(searched.status, PlanStatus::kSolved) << searched.message;
    EXPECT_FALSE(searched.metrics.repair.used);
    EXPECT_TRUE(searched.metrics.finisher.used);
    testutil::expect_valid_plan(data.bg.graph, data.inst, searched.solution);
  }
  // `--finisher none`: the scheduler alone, neither repaired nor searched (with its own, longer
  // watchdog it brings everyone home here).
  PlanOptions alone;
  alone.finish_with_search = false;
  const PlanResult left = solve(data.bg, data.inst, alone);
  ASSERT_EQ(left.status, PlanStatus::kSolved) << left.message;
  EXPECT_FALSE(left.metrics.repair.used);
  EXPECT_FALSE(left.metrics.finisher.used);
  testutil::expect_valid_plan(data.bg.graph, data.inst, left.solution);
}

}  // namespace
}  // namespace tracs
