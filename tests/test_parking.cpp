// Safe parking (parking_pibt.hpp): PIBT where a robot on its goal is released (walled for good)
// only when that shuts nobody off. Every plan or prefix goes through check_plan (conflicts,
// swaps, allowed moves), complete plans also through validate_solution.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <utility>

#include "scheduler_test_util.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/instance.hpp"
#include "tracs/lacam.hpp"
#include "tracs/map_io.hpp"
#include "tracs/parking_pibt.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/validator.hpp"
#include "trap_maps.hpp"

namespace tracs {
namespace {

using testutil::aisles;
using testutil::at;

struct Parked {
  ParkingReport report;
  Solution plan{Variant::kStay, {}};
};

Parked park(const RoutingGraph& g, const Instance& inst, ParkingOptions o = {},
            const Termination& stop = Termination(30, 100000)) {
  Parked out;
  out.report = park_with_pibt(g, inst.starts, inst.goals, o, stop, out.plan.paths);
  const bool solved = out.report.status == PlanStatus::kSolved;
  if (!out.report.used) return out;  // skipped: no paths
  const auto errors = testutil::check_plan(g, inst, out.plan, solved);
  EXPECT_TRUE(errors.empty()) << errors.front();
  if (solved) {
    EXPECT_TRUE(validate_solution(g.grid(), inst, out.plan).valid);
    EXPECT_EQ(out.report.at_goal, inst.size());
  }
  return out;
}

TEST(SafeParking, RobotNextToItsGoalLetsTheRobotsBehindItPassFirst) {
  // Robot 0 reaches its goal (2,2) in step 1, but walled there it would cut the one-way aisle
  // for the three robots behind it: it is not released, drives on, and comes back last.
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = testutil::parked_in_aisle(grid);
  const Parked res = park(g, inst);
  ASSERT_EQ(res.report.status, PlanStatus::kSolved);
  const auto& p0 = res.plan.paths[0];
  ASSERT_GE(p0.size(), 3u);
  EXPECT_EQ(p0[1], inst.goals[0]);
  std::size_t left = 0;  // first step off its goal after arriving
  for (std::size_t t = 2; t < p0.size() && left == 0; ++t) left = p0[t] != inst.goals[0] ? t : 0;
  EXPECT_GT(left, 0u) << "robot 0 stayed on its goal and blocked the aisle";
  EXPECT_GE(res.report.parked, inst.size() - 1);
}

TEST(SafeParking, RobotsStandingOnTheirGoalsInOneAisleAreReleasedTogether) {
  // Robots 1-5 start on their goals, filling the aisle segment x = 6..10 of row 2. Walling any
  // one alone would cut the others off; walling the deepest shuts in the rest, all on their
  // goals, so the five are released at once. Robot 0 then drives round to its goal.
  Grid grid;
  const RoutingGraph g = aisles(grid);
  Instance inst;
  inst.starts = {at(grid, 0, 0)};
  inst.goals = {at(grid, 3, 4)};
  for (int x = 6; x <= 10; ++x) {
    inst.starts.push_back(at(grid, x, 2));
    inst.goals.push_back(at(grid, x, 2));
  }
  const Parked res = park(g, inst);
  ASSERT_EQ(res.report.status, PlanStatus::kSolved);
  EXPECT_EQ(res.report.group_parks, 1u);
  EXPECT_GE(res.report.parked, inst.size() - 1);  // robot 0 may end on its goal unreleased
  for (std::size_t i = 1; i < inst.size(); ++i) {
    for (Cell c : res.plan.paths[i]) EXPECT_EQ(c, inst.goals[i]) << "robot " << i << " moved";
  }
}

// Robot 0 drives from (0,3) to its goal (4,2) in the one-way row 2; robots 1-3 follow it in
// from row 4 on their way to goals further east in that row. Walled at (4,2), robot 0 would
// shut in (1..3,2), the cells its followers drive through.
Instance followed_into_the_shadow(const Grid& grid) {
  Instance inst;
  inst.starts = {at(grid, 0, 3), at(grid, 1, 4), at(grid, 2, 4), at(grid, 3, 4)};
  inst.goals = {at(grid, 4, 2), at(grid, 7, 2), at(grid, 8, 2), at(grid, 9, 2)};
  return inst;
}

// The first step robot i stands on its goal, and whether it leaves it again afterwards.
std::pair<std::size_t, bool> arrival(const Parked& res, const Instance& inst, std::size_t i) {
  const auto& p = res.plan.paths[i];
  std::size_t first = 0;
  while (first < p.size() && p[first] != inst.goals[i]) ++first;
  bool left = false;
  for (std::size_t t = first; t < p.size(); ++t) left = left || p[t] != inst.goals[i];
  return {first, left};
}

TEST(SafeParking, ReservationKeepsFollowersOutOfTheShadowSoTheRobotParksAtOnce) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = followed_into_the_shadow(grid);
  // With the reservation (default): the followers are turned away at (0,2) and go round by
  // row 0; robot 0 parks on its first arrival.
  const Parked reserved = park(g, inst);
  ASSERT_EQ(reserved.report.status, PlanStatus::kSolved);
  const auto [first, left] = arrival(reserved, inst, 0);
  EXPECT_EQ(first, 5u);
  EXPECT_FALSE(left) << "robot 0 was pushed off its goal";
  for (std::size_t i = 1; i < inst.size(); ++i) {
    for (int x = 1; x <= 3; ++x) {
      for (Cell c : reserved.plan.paths[i])
        EXPECT_NE(c, at(grid, x, 2)) << "robot " << i << " entered the shadow";
    }
  }
  // Without reservations the followers come in behind it, and it must drive on and come back.
  ParkingOptions none;
  none.max_shadow = 0;
  const Parked open = park(g, inst, none);
  ASSERT_EQ(open.report.status, PlanStatus::kSolved);
  EXPECT_TRUE(arrival(open, inst, 0).second) << "robot 0 stayed on its goal with followers behind it";
  const auto& p0 = open.plan.paths[0];
  std::size_t home = p0.size() - 1;  // from this step on robot 0 stays on its goal
  while (home > 0 && p0[home - 1] == inst.goals[0]) --home;
  EXPECT_GT(home, 5u + 10u) << "a loop back takes more than ten steps";
}

TEST(SafeParking, NoReservationThatCouldNeverEndInARelease) {
  // On aisles(): robot 0 stands on its goal (4,2) and robot 1 on its goal (1,2), inside the
  // cells robot 0 would shut in. Walled together they would cut off robot 2's goal (3,2), so
  // robot 0 cannot be released before robot 2 parks. Were robot 0 to reserve those cells, it
  // would keep robot 2 out for good (warehouse-10-20 N=1000 locked rows this way).
  Grid grid;
  const RoutingGraph g = aisles(grid);
  Instance inst;
  inst.starts = {at(grid, 4, 2), at(grid, 1, 2), at(grid, 6, 4)};
  inst.goals = {at(grid, 4, 2), at(grid, 1, 2), at(grid, 3, 2)};
  ParkingOptions o;
  o.stall_steps = 100;
  const Parked res = park(g, inst, o);
  EXPECT_EQ(res.report.status, PlanStatus::kSolved) << res.report.stall;
}

TEST(SafeParking, FillsAnAisleFromTheFarEnd) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Parked res = park(g, testutil::goals_in_one_aisle(grid));
  EXPECT_EQ(res.report.status, PlanStatus::kSolved);
}

TEST(SafeParking, FullRingRotatesWithoutReleasingAnyone) {
  // No free cell: nobody can be walled without cutting the ring, and the rotation brings all
  // robots home in `shift` steps.
  testutil::Ring ring;
  const Parked res = park(ring.graph, testutil::ring_shift(ring, 3));
  ASSERT_EQ(res.report.status, PlanStatus::kSolved);
  EXPECT_EQ(res.report.steps, 3);
  EXPECT_EQ(res.report.parked, 0u);
}

TEST(SafeParking, StallsAsNoProgressWhenTheOrderCannotBeReached) {
  // A one-way ring keeps the robots' cyclic order; these goals ask for another one.
  testutil::Ring ring;
  Instance inst;
  inst.starts = {ring.cells[0], ring.cells[1], ring.cells[2]};
  inst.goals = {ring.cells[1], ring.cells[0], ring.cells[5]};
  ParkingOptions o;
  o.stall_steps = 20;
  const Parked res = park(ring.graph, inst, o);
  EXPECT_EQ(res.report.status, PlanStatus::kNoProgress);
  EXPECT_LE(res.report.steps, 4 * (o.stall_steps + 1));  // at most n + 1 stalls
  // The report names who is left and what holds them: robot 2 on its goal (4,1) would cut
  // the ring, and robot 0's goal with it.
  EXPECT_NE(res.report.stall.find("of the 3 left, 2 stand on their goals"), std::string::npos)
      << res.report.stall;
  EXPECT_NE(res.report.stall.find("robot 2 on its goal (4,1) would cut off robot 0's goal (1,0)"),
            std::string::npos)
      << res.report.stall;
  EXPECT_NE(res.report.stall.find("not moved since step"), std::string::npos) << res.report.stall;
}

TEST(SafeParking, LimitsGiveTheirStatusAndAValidPrefix) {
  Grid grid;
  const RoutingGraph g = aisles(grid);
  const Instance inst = testutil::goals_in_one_aisle(grid);
  const Parked steps = park(g, inst, {}, Termination(0, 5));
  EXPECT_EQ(steps.report.status, PlanStatus::kStepLimit);
  EXPECT_EQ(steps.plan.paths[0].size(), 6u);

  const Termination passed(1e-6, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(park(g, inst, {}, passed).report.status, PlanStatus::kTimeLimit);

  ParkingOptions tiny;
  tiny.max_memory_mb = 0;
  const Parked skipped = park(g, inst, tiny);
  EXPECT_FALSE(skipped.report.used);
  EXPECT_EQ(skipped.report.status, PlanStatus::kNoProgress);
}

// warehouse-10-20-10-2-1 (tests/data) with its random-1 scen: valid and the same for a seed.
TEST(SafeParking, WarehouseRunIsValidAndDeterministic) {
  const Grid grid = read_map(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  const Instance inst = make_instance(
      grid, read_scen(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1-random-1.scen"), 300);
  const BuiltGraph built = build_routing_graph(grid);
  const Parked a = park(built.graph, inst);
  const Parked b = park(built.graph, inst);
  EXPECT_EQ(a.plan.paths, b.plan.paths);
  EXPECT_GT(a.report.parked, inst.size() * 9 / 10);
  if (a.report.status != PlanStatus::kSolved) {  // what the planner then does: the search
    auto paths = a.plan.paths;
    const FinishReport fin = finish_with_lacam(built.graph, inst.goals, paths, {}, Termination(60, 0));
    ASSERT_EQ(fin.status, PlanStatus::kSolved);
    EXPECT_TRUE(validate_solution(grid, inst, Solution{Variant::kStay, paths}).valid);
  }
}

}  // namespace
}  // namespace tracs
