#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"

namespace tracs {
namespace {

// 4x3:  ..@.
//       ....
//       .@..
Grid small_grid() {
  std::istringstream in("type octile\nheight 3\nwidth 4\nmap\n..@.\n....\n.@..\n");
  return parse_map(in, "g.map");
}

Scenario scen_of(const std::string& rows) {
  std::istringstream in("version 1\n" + rows);
  return parse_scen(in, "s.scen");
}

std::string instance_error(const std::string& rows, std::size_t n) {
  try {
    make_instance(small_grid(), scen_of(rows), n);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string row(int sx, int sy, int gx, int gy, int w = 4, int h = 3) {
  return "0\tg.map\t" + std::to_string(w) + "\t" + std::to_string(h) + "\t" + std::to_string(sx) + "\t" +
         std::to_string(sy) + "\t" + std::to_string(gx) + "\t" + std::to_string(gy) + "\t0\n";
}

TEST(Instance, FirstNRowsAreTheRobots) {
  const Grid g = small_grid();
  const Instance inst = make_instance(g, scen_of(row(0, 0, 3, 2) + row(1, 0, 0, 2) + row(7, 7, 7, 7)), 2);
  ASSERT_EQ(inst.size(), 2u);
  EXPECT_EQ(inst.starts[0], g.cell({0, 0}));
  EXPECT_EQ(inst.goals[0], g.cell({3, 2}));
  EXPECT_EQ(inst.starts[1], g.cell({1, 0}));
  EXPECT_EQ(inst.goals[1], g.cell({0, 2}));
}

TEST(Instance, StartOrGoalOutsideMap) {
  EXPECT_EQ(instance_error(row(0, 0, 3, 2) + row(4, 0, 0, 0), 2),
            "s.scen:3: start (4,0) is outside the 4x3 map");
  EXPECT_EQ(instance_error(row(0, 0, 0, 3), 1), "s.scen:2: goal (0,3) is outside the 4x3 map");
  EXPECT_EQ(instance_error(row(-1, 0, 0, 1), 1), "s.scen:2: start (-1,0) is outside the 4x3 map");
}

TEST(Instance, StartOrGoalBlocked) {
  EXPECT_EQ(instance_error(row(2, 0, 0, 0), 1), "s.scen:2: start (2,0) is on a blocked cell");
  EXPECT_EQ(instance_error(row(0, 0, 1, 2), 1), "s.scen:2: goal (1,2) is on a blocked cell");
}

TEST(Instance, DuplicateStart) {
  EXPECT_EQ(instance_error(row(0, 0, 3, 2) + row(1, 1, 3, 1) + row(0, 0, 2, 2), 3),
            "s.scen:4: robots 0 and 2 share the start (0,0)");
}

TEST(Instance, DuplicateGoal) {
  EXPECT_EQ(instance_error(row(0, 0, 3, 2) + row(1, 1, 3, 2), 2),
            "s.scen:3: robots 0 and 1 share the goal (3,2)");
}

TEST(Instance, MoreRobotsThanRows) {
  EXPECT_EQ(instance_error(row(0, 0, 3, 2) + row(1, 0, 0, 2), 3),
            "s.scen: 3 robots asked but the scen holds only 2");
}

TEST(Instance, ScenForAnotherMapSize) {
  EXPECT_EQ(instance_error(row(0, 0, 3, 2, 5, 3), 1), "s.scen:2: row is for a 5x3 map but the map is 4x3");
}

TEST(Instance, UnreachableGoal) {
  std::istringstream in("type octile\nheight 1\nwidth 3\nmap\n.@.\n");
  const Grid g = parse_map(in, "g.map");
  try {
    make_instance(g, scen_of(row(0, 0, 2, 0, 3, 1)), 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.scen:2: goal (2,0) is unreachable from start (0,0)");
  }
}

TEST(Instance, MovingAiScenLoads) {
  const std::string dir = TRACS_TEST_DATA;
  const Grid g = read_map(dir + "/warehouse-10-20-10-2-1.map");
  const Scenario s = read_scen(dir + "/warehouse-10-20-10-2-1-random-1.scen");
  const Instance inst = make_instance(g, s, 500);
  EXPECT_EQ(inst.size(), 500u);
  EXPECT_EQ(inst.starts[0], g.cell({143, 57}));
}

TEST(Instance, RandomInstanceIsSeededAndDistinct) {
  const Grid g = read_map(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  const Instance a = random_instance(g, 300, 7);
  const Instance b = random_instance(g, 300, 7);
  const Instance c = random_instance(g, 300, 8);
  EXPECT_EQ(a.starts, b.starts);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_NE(a.starts, c.starts);
  EXPECT_EQ(std::set<Cell>(a.starts.begin(), a.starts.end()).size(), 300u);
  EXPECT_EQ(std::set<Cell>(a.goals.begin(), a.goals.end()).size(), 300u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(g.is_free(a.starts[i]));
    EXPECT_TRUE(g.is_free(a.goals[i]));
  }
  EXPECT_THROW(random_instance(g, g.free_count() + 1, 1), std::invalid_argument);
}

TEST(Instance, ScenRowsRoundTripThroughMakeInstance) {
  const Grid g = small_grid();
  const Instance inst = random_instance(g, 5, 3);
  const auto rows = scen_rows(g, inst, "g.map");
  ASSERT_EQ(rows.size(), 5u);
  std::stringstream s;
  write_scen(s, rows);
  const Instance back = make_instance(g, parse_scen(s, "r.scen"), 5);
  EXPECT_EQ(back.starts, inst.starts);
  EXPECT_EQ(back.goals, inst.goals);
  // (0,0) -> (3,2) is 5 moves: bucket floor(5/4) = 1.
  const auto one = scen_rows(g, Instance{{g.cell({0, 0})}, {g.cell({3, 2})}}, "g.map");
  EXPECT_EQ(one[0].bucket, 1);
  EXPECT_DOUBLE_EQ(one[0].optimal, 5.0);
}

}  // namespace
}  // namespace tracs
