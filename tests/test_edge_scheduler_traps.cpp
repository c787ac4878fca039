// EdgeScheduler on hand-made traps (issue 4.2): every plan checked for conflicts and moves.
#include <gtest/gtest.h>

#include "scheduler_test_util.hpp"
#include "tracs/edge_scheduler.hpp"
#include "tracs/validator.hpp"
#include "trap_maps.hpp"

namespace tracs {
namespace {

using testutil::aisles;
using testutil::at;
using testutil::lane;
using testutil::lane_crossing;
using testutil::Ring;

ScheduleResult schedule(const RoutingGraph& g, const Instance& inst, SchedulerOptions opt) {
  EdgeScheduler sched(g, opt);
  ScheduleResult res = sched.run(inst, testutil::shortest_routes(g, inst), Termination(30.0, 100000));
  const auto errors = testutil::check_plan(g, inst, res.solution, res.status == PlanStatus::kSolved);
  EXPECT_TRUE(errors.empty()) << errors.front();
  EXPECT_EQ(res.solution.variant, opt.variant);
  return res;
}

TEST(EdgeSchedulerTraps, FullRingRotates) {
  Ring ring;
  const Instance inst = testutil::ring_shift(ring, 3);
  const std::size_t n = ring.cells.size();
  for (Variant v : {Variant::kStay, Variant::kVanish}) {
    SchedulerOptions opt;
    opt.variant = v;
    const ScheduleResult res = schedule(ring.graph, inst, opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
    // Everyone rotates together: three steps each.
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(res.finish[i], 3) << "robot " << i;
    EXPECT_EQ(res.stats.contention_events, 0);
  }
}

// Under vanish a robot that starts on its goal leaves the floor at once: a robot whose way
// runs through that cell drives on (it used to wait behind it forever).
TEST(EdgeSchedulerTraps, VanishRobotStartingOnItsGoalLeavesAtOnce) {
  Ring ring;
  Instance inst;
  inst.starts = {ring.cells[2], ring.cells[0]};
  inst.goals = {ring.cells[2], ring.cells[4]};
  SchedulerOptions opt;
  opt.variant = Variant::kVanish;
  const ScheduleResult res = schedule(ring.graph, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  EXPECT_EQ(res.finish[0], 0);
  EXPECT_EQ(res.finish[1], 4);  // no wait: cells 1, 2, 3, 4
  EXPECT_EQ(res.solution.paths[0].size(), 1u);
}

// Under vanish a robot leaves the floor the step it first reaches its goal, also when its route
// runs over the goal before it ends (a route into a two-way lane past the goal and back, as a
// hybrid route through a maze can be): the plan stops there, and the validator agrees.
TEST(EdgeSchedulerTraps, VanishRobotLeavesWhereItsRouteFirstReachesItsGoal) {
  const Grid grid = testutil::grid_from({"....."});
  const RoutingGraph g = testutil::open_graph(grid);
  Instance inst;
  inst.starts = {grid.cell({0, 0})};
  inst.goals = {grid.cell({2, 0})};
  const std::vector<Cell> past = {grid.cell({0, 0}), grid.cell({1, 0}), grid.cell({2, 0}), grid.cell({3, 0}),
                                  grid.cell({2, 0})};
  for (const Variant v : {Variant::kVanish, Variant::kStay}) {
    SchedulerOptions opt;
    opt.variant = v;
    const ScheduleResult res = EdgeScheduler(g, opt).run(inst, {past}, Termination(30.0, 1000));
    ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
    EXPECT_TRUE(validate_solution(grid, inst, res.solution).valid);
    // stay: the route is driven as given, the goal kept from step 4 on
    EXPECT_EQ(res.finish[0], v == Variant::kVanish ? 2 : 4);
    EXPECT_EQ(res.solution.paths[0].size(), v == Variant::kVanish ? 3u : 5u);
  }
}

TEST(EdgeSchedulerTraps, FullRingRotatesUnderTightCapacity) {
  Ring ring;
  const Instance inst = testutil::ring_shift(ring, 5);
  SchedulerOptions opt;
  opt.rho = 0.2;
  opt.headway = 2;
  const ScheduleResult res = schedule(ring.graph, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  EXPECT_GT(res.stats.waivers, 0);  // the full ring exceeds C(e); waivers keep it turning
}

TEST(EdgeSchedulerTraps, ParkedRobotInOneWayAisleMakesWay) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const ScheduleResult res = schedule(g, testutil::parked_in_aisle(grid), SchedulerOptions{});
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  EXPECT_GT(res.stats.yields, 0);  // robot 0 parks first and must let the others through
}

TEST(EdgeSchedulerTraps, AllGoalsInOneAisle) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  for (Variant v : {Variant::kStay, Variant::kVanish}) {
    SchedulerOptions opt;
    opt.variant = v;
    const ScheduleResult res = schedule(g, testutil::goals_in_one_aisle(grid), opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << to_string(v) << ": " << res.message;
  }
}

TEST(EdgeSchedulerTraps, TwoWayLaneEnteredFromBothEndsVanish) {
  Grid grid;
  const RoutingGraph g = lane(grid);
  ASSERT_TRUE(g.is_two_way(at(grid, 4, 1)));
  SchedulerOptions opt;
  opt.variant = Variant::kVanish;
  const ScheduleResult res = schedule(g, lane_crossing(grid), opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
}

// The scheduler alone does not solve this one under stay: a robot waiting on the lane's portal
// for the direction lock and a robot leaving the lane face each other. It ends in kNoProgress
// with a message and a valid prefix; the planner's configuration search then finishes it
// (test_lacam.cpp, PlannerTraps.TwoWayLaneEnteredFromBothEndsStay).
TEST(EdgeSchedulerTraps, TwoWayLaneFailureIsCleanUnderStay) {
  Grid grid;
  const RoutingGraph g = lane(grid);
  const ScheduleResult res = schedule(g, lane_crossing(grid), SchedulerOptions{});  // checks the prefix
  if (res.status != PlanStatus::kSolved) {
    EXPECT_EQ(res.status, PlanStatus::kNoProgress);
    EXPECT_NE(res.message.find("robot"), std::string::npos);
  }
}

TEST(EdgeSchedulerTraps, ImpossibleSwapEndsInNoProgressNamingRobots) {
  const Grid grid = testutil::grid_from({"..."});
  const RoutingGraph g = RoutingGraph::from_moves(grid, std::vector<std::uint8_t>(3, kEast | kWest));
  Instance inst;
  inst.starts = {at(grid, 0, 0), at(grid, 2, 0)};
  inst.goals = {at(grid, 2, 0), at(grid, 0, 0)};
  const ScheduleResult res = schedule(g, inst, SchedulerOptions{});
  EXPECT_EQ(res.status, PlanStatus::kNoProgress);
  EXPECT_NE(res.message.find("robot 0"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("since step"), std::string::npos) << res.message;
}

TEST(EdgeSchedulerTraps, StepLimitStopsTheRun) {
  Ring ring;
  Instance inst;
  inst.starts = {ring.cells[0]};
  inst.goals = {ring.cells[10]};
  EdgeScheduler sched(ring.graph, SchedulerOptions{});
  const ScheduleResult res = sched.run(inst, testutil::shortest_routes(ring.graph, inst), Termination(0, 4));
  EXPECT_EQ(res.status, PlanStatus::kStepLimit);
  EXPECT_EQ(res.solution.paths[0].size(), 5u);  // steps 0..4 executed, a valid prefix
  EXPECT_NE(res.message.find("step 4"), std::string::npos) << res.message;
}

}  // namespace
}  // namespace tracs
