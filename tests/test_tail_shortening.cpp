// Tail shortening (tail_shortening.hpp): exact small plans, the trigger, the deadline, and the
// planner's pass on fleets whose scheduler run and search leave a long tail. Every plan goes
// through the validator and check_plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/planner.hpp"
#include "tracs/tail_shortening.hpp"

namespace tracs {
namespace {

using testutil::at;
using testutil::instance_of;
using testutil::open_graph;

using testutil::expect_valid_stay_paths;

TailOptions always() {
  TailOptions o;
  o.ratio = 0;
  return o;
}

TEST(TailShortening, MovesTheLastRobotEarlierAlone) {
  // Robot 0 waits six steps for nothing; robot 1 is done after two moves.
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  std::vector<std::vector<Cell>> paths = {{a(0), a(0), a(0), a(0), a(0), a(0), a(0), a(1), a(2), a(3), a(4)},
                                          {b(4), b(3), b(2)}};
  expect_valid_stay_paths(g, paths);
  const TailReport r = shorten_tail(g, instance_of(paths), paths, always());
  EXPECT_TRUE(r.used);
  EXPECT_EQ(r.makespan_before, 10);
  EXPECT_EQ(r.makespan_after, 4);
  EXPECT_EQ(r.flowtime_before, 12);
  EXPECT_EQ(r.flowtime_after, 6);
  EXPECT_EQ(r.shortened, 1U);
  EXPECT_EQ(paths[0], (std::vector<Cell>{a(0), a(1), a(2), a(3), a(4)}));
  expect_valid_stay_paths(g, paths);
}

TEST(TailShortening, MovesTheRobotInTheWayToo) {
  // A corridor with a pocket under its middle. Robot 1 stands in the corridor for eight steps
  // before it drops into the pocket, its goal, and robot 0 waits behind it. Alone, robot 0
  // cannot end earlier; with robot 1 going first it can: 4 + 1 instead of 11 + 9.
  const Grid grid = testutil::grid_from({".....", "@@.@@"});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const Cell pocket = at(grid, 2, 1);
  std::vector<std::vector<Cell>> paths = {
      {a(0), a(0), a(0), a(0), a(0), a(0), a(0), a(0), a(1), a(2), a(3), a(4)},
      {a(2), a(2), a(2), a(2), a(2), a(2), a(2), a(2), a(2), pocket}};
  expect_valid_stay_paths(g, paths);
  const TailReport r = shorten_tail(g, instance_of(paths), paths, always());
  EXPECT_EQ(r.makespan_before, 11);
  EXPECT_EQ(r.makespan_after, 4);
  EXPECT_EQ(r.flowtime_after, 5);
  EXPECT_EQ(r.shortened, 1U);
  EXPECT_GT(r.searches, 1U);  // the search alone failed first
  EXPECT_EQ(paths[0], (std::vector<Cell>{a(0), a(1), a(2), a(3), a(4)}));
  EXPECT_EQ(paths[1], (std::vector<Cell>{a(2), pocket}));
  expect_valid_stay_paths(g, paths);
}

TEST(TailShortening, ReplansTheLateRobotsTogether) {
  // The corridor and pocket above, and three robots on a row of their own that finish after one
  // move, so that robots 0 and 1 are the late ones. With no neighbourhood around robot 0
  // (group_tries = 0) only the group of late robots, robot 0 first, can move it earlier.
  const Grid grid = testutil::grid_from({".....@@@@", "@@.@@@@@@", "@@@@@@@@@", "........."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto d = [&](int x) { return at(grid, x, 3); };
  const Cell pocket = at(grid, 2, 1);
  const std::vector<std::vector<Cell>> given = {
      {a(0), a(0), a(0), a(0), a(0), a(0), a(0), a(0), a(1), a(2), a(3), a(4)},
      {a(2), a(2), a(2), a(2), a(2), a(2), a(2), a(2), a(2), pocket},
      {d(0), d(1)},
      {d(3), d(4)},
      {d(6), d(7)}};
  expect_valid_stay_paths(g, given);
  TailOptions o;
  o.ratio = 1;  // the median finish is 1: robots 0 and 1 finish after it
  o.group_tries = 0;
  o.neighborhood = 1;  // late groups of one (robot 0 alone again: skipped) and of two
  std::vector<std::vector<Cell>> paths = given;
  const TailReport r = shorten_tail(g, instance_of(paths), paths, o);
  EXPECT_EQ(r.finish_median, 1);
  EXPECT_EQ(r.makespan_before, 11);
  EXPECT_EQ(r.makespan_after, 4);
  EXPECT_EQ(r.flowtime_after, 4 + 1 + 3);
  EXPECT_EQ(r.late_kept, 1U);
  EXPECT_EQ(paths[0], (std::vector<Cell>{a(0), a(1), a(2), a(3), a(4)}));
  EXPECT_EQ(paths[1], (std::vector<Cell>{a(2), pocket}));
  expect_valid_stay_paths(g, paths);
  // Without the late group nothing moves robot 0 (nor, beyond it, robot 1 first: that frees
  // robot 0's way too).
  o.late_group = false;
  o.beyond_last = false;
  paths = given;
  const TailReport without = shorten_tail(g, instance_of(paths), paths, o);
  EXPECT_EQ(without.makespan_after, 11);
  EXPECT_EQ(without.late_kept, 0U);
  EXPECT_EQ(paths, given);
}

TEST(TailShortening, LeavesAnEvenEndAlone) {
  // Both robots wait needlessly, but neither ends more than twice as late as the median: by the
  // default ratio the pass does not run and the plan stays as it is.
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const auto b = [&](int x) { return at(grid, x, 1); };
  const std::vector<std::vector<Cell>> given = {{a(0), a(0), a(0), a(1), a(2)},
                                                {b(0), b(0), b(0), b(1), b(2)}};
  std::vector<std::vector<Cell>> paths = given;
  const TailReport r = shorten_tail(g, instance_of(paths), paths);
  EXPECT_FALSE(r.used);
  EXPECT_EQ(r.makespan_before, 4);
  EXPECT_EQ(r.makespan_after, 4);
  EXPECT_EQ(paths, given);
  TailOptions off = always();
  off.enabled = false;
  EXPECT_FALSE(shorten_tail(g, instance_of(paths), paths, off).used);
  EXPECT_EQ(paths, given);
}

TEST(TailShortening, APassedDeadlineLeavesThePlanValid) {
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph g = open_graph(grid);
  const auto a = [&](int x) { return at(grid, x, 0); };
  const std::vector<std::vector<Cell>> given = {{a(0), a(0), a(0), a(0), a(1), a(2)}};
  std::vector<std::vector<Cell>> paths = given;
  const Termination passed(0.001, 0, std::chrono::steady_clock::now() - std::chrono::seconds(1));
  const TailReport r = shorten_tail(g, instance_of(paths), paths, always(), &passed);
  EXPECT_TRUE(r.cut_short);
  EXPECT_EQ(paths, given);
  expect_valid_stay_paths(g, paths);
}

// The planner's options with the repair of robots left short off: the search finishes them.
PlanOptions searched() {
  PlanOptions o;
  o.repair.up_to = 0;
  return o;
}

// warehouse-20-40-10-2-1, random-1, N = 1000: the scheduler leaves two robots to its search,
// which finishes them long after the rest.
TEST(TailShortening, ThePlannerCutsTheTailOfASearchedPlan) {
  const auto data =
      testutil::data_instance("warehouse-20-40-10-2-1.map", "warehouse-20-40-10-2-1-random-1.scen", 1000);
  PlanOptions off = searched();
  off.tail.enabled = false;
  const PlanResult before = solve(data.bg, data.inst, off);
  ASSERT_EQ(before.status, PlanStatus::kSolved) << before.message;
  ASSERT_TRUE(before.metrics.finisher.used);
  const PlanResult res = solve(data.bg, data.inst, searched());
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const TailReport& t = res.metrics.tail;
  EXPECT_TRUE(t.used);
  EXPECT_EQ(t.makespan_before, before.metrics.makespan);
  EXPECT_EQ(t.flowtime_before, before.metrics.flowtime);
  EXPECT_LT(2 * t.makespan_after, t.makespan_before);  // more than halved
  EXPECT_LT(t.flowtime_after, t.flowtime_before);
  EXPECT_EQ(res.metrics.makespan, t.makespan_after);
  EXPECT_EQ(res.metrics.flowtime, t.flowtime_after);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(data.bg.graph, data.inst, res.solution);
  // The same plan again: the pass is bounded by searches, not by time.
  const PlanResult again = solve(data.bg, data.inst, searched());
  EXPECT_EQ(again.solution.paths, res.solution.paths);
}

// warehouse-20-40-10-2-1, random-24, N = 1000: five robots finish after step 850, their goals
// on each other's ways in a pocket that parked robots close; no neighbourhood around the last
// one moves it, the group of the late robots does.
TEST(TailShortening, TheLateGroupOpensAPocketOfLateRobots) {
  const auto data =
      testutil::data_instance("warehouse-20-40-10-2-1.map", "warehouse-20-40-10-2-1-random-24.scen", 1000);
  PlanOptions without = searched();
  without.tail.late_group = false;
  without.tail.beyond_last = false;  // the far-late robots moved one by one open it too
  const PlanResult before = solve(data.bg, data.inst, without);
  ASSERT_EQ(before.status, PlanStatus::kSolved) << before.message;
  ASSERT_TRUE(before.metrics.tail.used);
  EXPECT_EQ(before.metrics.tail.late_kept, 0U);
  EXPECT_GT(2 * before.metrics.tail.makespan_after, before.metrics.tail.makespan_before);  // not halved
  const PlanResult res = solve(data.bg, data.inst, searched());
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  const TailReport& t = res.metrics.tail;
  EXPECT_GE(t.late_kept, 1U);
  EXPECT_EQ(t.makespan_before, before.metrics.tail.makespan_before);
  EXPECT_LT(2 * t.makespan_after, t.makespan_before);  // more than halved
  EXPECT_LT(t.flowtime_after, before.metrics.tail.flowtime_after);
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(data.bg.graph, data.inst, res.solution);
}

// Stress seed 1712 (tests/data/stress-1712.*): 74 robots on a 14x30 layout, with the stress
// run's rho, headway and k. After the polish the last robot (step 138) cannot end earlier, alone
// or in any group; the pass then moves the other robots that finish far late, none of them past
// step 138, and that frees the last one's way (measured: makespan 138 -> 47, flowtime 2,000 ->
// 1,616).
TEST(TailShortening, GoesOnWithTheFarLateRobotsWhenTheLastIsStuck) {
  const auto d = testutil::data_instance("stress-1712.map", "stress-1712.scen", 74);
  PlanOptions opt;
  opt.rho = 0.1576;
  opt.headway = 2;
  opt.router.k = 6;
  opt.time_limit_s = 120;
  opt.lacam.restart = 0;  // the plan measured above (with restarts, one the tail does not need)
  opt.tail.beyond_last = false;
  const PlanResult stuck = solve(d.bg, d.inst, opt);
  ASSERT_EQ(stuck.status, PlanStatus::kSolved) << stuck.message;
  testutil::expect_valid_plan(d.bg.graph, d.inst, stuck.solution);
  const TailReport& s = stuck.metrics.tail;
  ASSERT_TRUE(s.used);
  EXPECT_EQ(s.shortened, 0U);
  EXPECT_EQ(s.makespan_after, s.makespan_before);

  opt.tail.beyond_last = true;
  const PlanResult res = solve(d.bg, d.inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  EXPECT_TRUE(res.metrics.validated);
  testutil::expect_valid_plan(d.bg.graph, d.inst, res.solution);
  const TailReport& t = res.metrics.tail;
  EXPECT_EQ(t.makespan_before, s.makespan_before);
  EXPECT_GT(t.shortened, 1U);
  EXPECT_LT(2 * t.makespan_after, t.makespan_before);  // more than halved
  EXPECT_LT(t.flowtime_after, s.flowtime_after);
  EXPECT_EQ(res.metrics.makespan, t.makespan_after);
  EXPECT_EQ(solve(d.bg, d.inst, opt).solution.paths, res.solution.paths);
}

}  // namespace
}  // namespace tracs
