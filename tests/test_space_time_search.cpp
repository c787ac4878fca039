// Safe-interval search for one robot among fixed paths (src/space_time_search.hpp), the low
// level of plan improvement: exact paths on a tiny corridor, where the only way through is a
// long wait next to a cell that other robots cross every other step; and the widening bound on
// a room whose goal can be entered only late.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "occupancy_table.hpp"
#include "scheduler_test_util.hpp"
#include "space_time_search.hpp"
#include "tracs/goal_distances.hpp"

namespace tracs::improve_detail {
namespace {

using testutil::open_graph;

// Row 0 is the corridor A=(0,0) B=(1,0) C=(2,0) ... G=(7,0); row 2, walled off, is where the
// other robots come from and go back to. B is crossed at steps 1, 3, ..., 19 and C is held
// until step 20, so the robot must wait on A until step 19, and be on B exactly at step 20.
class BusyCorridor : public ::testing::Test {
 protected:
  BusyCorridor()
      : grid(testutil::grid_from({"........@@@@", "@@@@@@@@@@@@", "............"})),
        graph(open_graph(grid)),
        moves(graph),
        occ(moves.size()) {
    std::int32_t robot = 0;
    for (int step = 1; step <= 19; step += 2, ++robot) {  // over B at `step`, from row 2 and back
      const std::int32_t home = id(robot, 2);
      DensePath p(static_cast<std::size_t>(step), home);
      p.push_back(id(1, 0));
      p.push_back(home);
      occ.add(robot, p);
    }
    DensePath holder(21, id(2, 0));  // C for steps 0..20, then away
    holder.push_back(id(11, 2));
    occ.add(robot, holder);
  }
  std::int32_t id(int x, int y) const { return moves.id(grid.cell({x, y})); }
  bool plan(std::int32_t horizon, DensePath& out, std::size_t widen_after = 0) {
    GoalDistances dist(moves, std::vector<std::int32_t>{id(7, 0)});
    SpaceTimeSearch search(moves);
    return search.plan(occ, dist.table(0), id(0, 0), id(7, 0), SearchLimits{horizon, 10'000, widen_after},
                       out);
  }

  Grid grid;
  RoutingGraph graph;
  MoveTable moves;
  OccupancyTable occ;
};

TEST_F(BusyCorridor, WaitsOnTheCellBeforeTheBusyOneUntilTheWayIsFree) {
  DensePath out;
  ASSERT_TRUE(plan(1000, out));
  DensePath want(20, id(0, 0));
  for (int x = 1; x <= 7; ++x) want.push_back(id(x, 0));  // B at 20, C at 21, G at 26
  EXPECT_EQ(out, want);
  EXPECT_TRUE(occ.fits(out));
}

TEST_F(BusyCorridor, NoPathWhenTheHorizonIsBeforeTheEarliestFinish) {
  DensePath out;
  EXPECT_FALSE(plan(25, out));
  EXPECT_TRUE(plan(26, out));
}

// Two rows of five; another robot waits under the goal (2,0) and crosses it at step 6 on its
// way back down. Under `stay` the robot may park there only from step 7; under `vanish` it
// arrives at step 2 and leaves, and the crossing robot comes after it.
TEST(SpaceTimeSearch, UnderVanishAnyArrivalOnTheGoalEndsThePath) {
  const Grid grid = testutil::grid_from({".....", "....."});
  const RoutingGraph graph = open_graph(grid);
  const MoveTable moves(graph);
  const auto id = [&](int x, int y) { return moves.id(grid.cell({x, y})); };
  DensePath other(6, id(2, 1));
  other.push_back(id(2, 0));
  other.push_back(id(2, 1));
  other.push_back(id(3, 1));
  for (const bool vanish : {false, true}) {
    OccupancyTable occ(moves.size(), vanish);
    occ.add(1, other);
    GoalDistances dist(moves, std::vector<std::int32_t>{id(2, 0)});
    SpaceTimeSearch search(moves);
    DensePath out;
    SearchLimits limits{.horizon = 100, .max_expansions = 1000, .vanish = vanish};
    ASSERT_TRUE(search.plan(occ, dist.table(0), id(0, 0), id(2, 0), limits, out)) << vanish;
    EXPECT_EQ(out.size(), vanish ? 3u : 8u) << vanish;
    EXPECT_EQ(out.back(), id(2, 0));
    if (vanish) {
      EXPECT_EQ(out, (DensePath{id(0, 0), id(1, 0), id(2, 0)}));
    }
    EXPECT_TRUE(occ.fits(out)) << vanish;
  }
}

// The tables the replanning makes are handed on to the neighbourhood search, which reads
// has_table() to take exact lower bounds from them: a table counts once started and kept, and
// not after reset() or past the memory bound.
TEST_F(BusyCorridor, DistanceTablesCountAsMadeOnceStartedAndKept) {
  GoalDistances dist(moves, std::vector<std::int32_t>{id(7, 0), id(0, 0)});
  EXPECT_FALSE(dist.has_table(0));
  EXPECT_EQ(dist.get(0, id(7, 0)), 0U);  // the goal itself needs no table
  EXPECT_FALSE(dist.has_table(0));
  EXPECT_EQ(dist.get(0, id(3, 0)), 4U);
  EXPECT_TRUE(dist.has_table(0));
  EXPECT_FALSE(dist.has_table(1));
  dist.reset(0);
  EXPECT_FALSE(dist.has_table(0));
  dist.set_memory_bound(1);  // no table kept: each one is a scratch table
  EXPECT_EQ(dist.table(1)[static_cast<std::size_t>(id(7, 0))], 7U);
  EXPECT_FALSE(dist.has_table(1));
}

// A 30x30 open room whose far corner G, the goal, is held until step 59, while both cells next
// to it are held until step 64: the goal is free from 60 but can be entered only at 66. Every
// state of the room ties at f = 60 (it could still arrive by then), so the fastest-path search
// expands the whole room before it tries a later arrival; widening, after a few expansions,
// goes on to the later arrivals nearest the goal first.
class LateGoal : public ::testing::Test {
 protected:
  LateGoal() : grid(room()), graph(open_graph(grid)), moves(graph), occ(moves.size()) {
    hold(0, {29, 29}, 60);  // G, steps 0..59
    hold(1, {28, 29}, 65);  // its neighbours, steps 0..64
    hold(2, {29, 28}, 65);
  }
  static Grid room() {
    std::vector<std::string> rows(30, std::string(30, '.'));
    rows.push_back(std::string(30, '@'));
    rows.push_back(std::string(30, '.'));  // the holders' homes, walled off
    return testutil::grid_from(rows);
  }
  std::int32_t id(int x, int y) const { return moves.id(grid.cell({x, y})); }
  // Robot r on `at` for steps 0..steps-1, then at home for good.
  void hold(std::int32_t r, Point at, int steps) {
    DensePath p(static_cast<std::size_t>(steps), id(at.x, at.y));
    p.push_back(id(r, 31));
    occ.add(r, p);
  }
  std::size_t plan(std::size_t widen_after, DensePath& out) {
    GoalDistances dist(moves, std::vector<std::int32_t>{id(29, 29)});
    SpaceTimeSearch search(moves);
    const SearchLimits limits{1000, 100'000, widen_after};
    EXPECT_TRUE(search.plan(occ, dist.table(0), id(0, 0), id(29, 29), limits, out));
    return search.expanded();
  }

  Grid grid;
  RoutingGraph graph;
  MoveTable moves;
  OccupancyTable occ;
};

TEST_F(LateGoal, WideningFindsTheLateArrivalWithoutExpandingTheRoom) {
  DensePath exact, widened;
  const std::size_t all = plan(0, exact);
  EXPECT_EQ(exact.size(), 67U);  // on the goal at step 66, the earliest it can be entered
  EXPECT_GE(all, 850U);          // about every cell of the room
  const std::size_t few = plan(50, widened);
  EXPECT_LT(few * 2, all);
  // At most one step later per 50 expansions; here it is no later at all.
  EXPECT_LE(widened.size(), exact.size() + few / 50);
  EXPECT_EQ(widened.size(), exact.size());
  for (const DensePath* p : {&exact, &widened}) {
    EXPECT_EQ(p->front(), id(0, 0));
    EXPECT_EQ(p->back(), id(29, 29));
    EXPECT_TRUE(occ.fits(*p));
  }
}

TEST_F(BusyCorridor, WideningKeepsTheOnlyWayThrough) {
  // The corridor has one way: widened or not, the same wait and the same path.
  DensePath exact, widened;
  ASSERT_TRUE(plan(1000, exact));
  ASSERT_TRUE(plan(1000, widened, 1));
  EXPECT_EQ(widened, exact);
  EXPECT_FALSE(plan(25, widened, 1));
}

}  // namespace
}  // namespace tracs::improve_detail
