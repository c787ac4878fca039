// Safe-interval search for one robot among fixed paths (src/space_time_search.hpp), the low
// level of plan improvement: exact paths on a tiny corridor, where the only way through is a
// long wait next to a cell that other robots cross every other step.
#include <gtest/gtest.h>

#include <cstdint>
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
  bool plan(std::int32_t horizon, DensePath& out) {
    GoalDistances dist(moves, std::vector<std::int32_t>{id(7, 0)});
    SpaceTimeSearch search(moves);
    return search.plan(occ, dist.table(0), id(0, 0), id(7, 0), SearchLimits{horizon, 10'000}, out);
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

}  // namespace
}  // namespace tracs::improve_detail
