#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tracs/map_io.hpp"
#include "tracs/validator.hpp"

namespace tracs {
namespace {

// 5x3:  .....
//       .@...
//       .....
Grid grid() {
  std::istringstream in("type octile\nheight 3\nwidth 5\nmap\n.....\n.@...\n.....\n");
  return parse_map(in, "g.map");
}

class ValidatorTest : public ::testing::Test {
 protected:
  Cell c(int x, int y) const { return g.cell({x, y}); }
  std::vector<Cell> path(std::initializer_list<Point> pts) const {
    std::vector<Cell> out;
    for (Point p : pts) out.push_back(g.cell(p));
    return out;
  }
  // Robots' starts/goals are the first/last cell of the given paths.
  Instance instance_of(const Solution& s) const {
    Instance inst;
    for (const auto& p : s.paths) {
      inst.starts.push_back(p.front());
      inst.goals.push_back(p.back());
    }
    return inst;
  }
  ValidationReport check(const Solution& s, Variant v = Variant::kStay) const {
    Solution copy = s;
    copy.variant = v;
    return validate_solution(g, instance_of(s), copy);
  }
  static std::string kinds(const ValidationReport& r) {
    std::string out;
    for (const auto& v : r.violations) out += std::string(to_string(v.kind)) + ";";
    return out;
  }

  Grid g = grid();
};

TEST_F(ValidatorTest, ValidPlanAndLacam3Costs) {
  Solution s;
  s.paths = {path({{0, 0}, {1, 0}, {2, 0}, {3, 0}}),  // arrives at 3
             path({{4, 2}, {3, 2}, {3, 2}}),          // arrives at 1, then waits
             path({{0, 2}, {0, 2}})};                 // starts on its goal: cost 0
  const auto r = check(s);
  EXPECT_TRUE(r.valid) << r.violations.front().describe();
  EXPECT_EQ(r.soc, 4);
  EXPECT_EQ(r.makespan, 3);
}

TEST_F(ValidatorTest, LeavingTheGoalCountsUntilTheLastArrival) {
  Solution s;
  s.paths = {path({{0, 0}, {1, 0}, {0, 0}, {0, 1}, {0, 0}})};
  const auto r = check(s);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.soc, 4);
  EXPECT_EQ(r.makespan, 4);
}

TEST_F(ValidatorTest, FollowingAndRotationsAreAllowed) {
  Solution follow;  // a train of three moving east into vacated cells
  follow.paths = {path({{2, 0}, {3, 0}}), path({{1, 0}, {2, 0}}), path({{0, 0}, {1, 0}})};
  EXPECT_TRUE(check(follow).valid);
  Solution rotate;  // four robots turn around the 2x2 block (2,0),(3,0),(3,1),(2,1)
  rotate.paths = {path({{2, 0}, {3, 0}}), path({{3, 0}, {3, 1}}), path({{3, 1}, {2, 1}}),
                  path({{2, 1}, {2, 0}})};
  EXPECT_TRUE(check(rotate).valid) << kinds(check(rotate));
}

TEST_F(ValidatorTest, RobotCount) {
  Solution s;
  s.paths = {path({{0, 0}}), path({{4, 0}})};
  Instance inst = instance_of(s);
  inst.starts.push_back(c(0, 2));
  inst.goals.push_back(c(0, 2));
  const auto r = validate_solution(g, inst, s);
  ASSERT_EQ(kinds(r), "robot_count;");
  EXPECT_EQ(r.violations[0].robot, 2);
  EXPECT_EQ(r.violations[0].other, 3);
  EXPECT_EQ(r.violations[0].describe(), "robot count: the plan has 2 paths, the instance 3 robots");
}

TEST_F(ValidatorTest, MissingStep) {
  Solution s;
  s.paths = {{c(0, 0), kNoCell, c(2, 0)}, path({{4, 2}, {4, 1}, {4, 0}})};
  const auto r = check(s);
  ASSERT_EQ(kinds(r), "missing_step;");
  EXPECT_EQ(r.violations[0].step, 1);
  EXPECT_EQ(r.violations[0].robot, 0);
  EXPECT_EQ(r.violations[0].describe(), "missing step 1: robot 0 has no cell");
  Solution empty;
  empty.paths = {{}};
  const auto e = validate_solution(g, Instance{{c(0, 0)}, {c(0, 0)}}, empty);
  EXPECT_EQ(kinds(e), "missing_step;");
}

TEST_F(ValidatorTest, WrongStartAndWrongGoal) {
  Solution s;
  s.paths = {path({{0, 0}, {1, 0}}), path({{4, 2}, {4, 1}})};
  Instance inst = instance_of(s);
  inst.starts[0] = c(0, 1);
  inst.goals[1] = c(4, 0);
  const auto r = validate_solution(g, inst, s);
  ASSERT_EQ(kinds(r), "wrong_start;wrong_goal;");
  EXPECT_EQ(r.violations[0].describe(), "wrong start: robot 0 starts at (0,0), its start is (0,1)");
  EXPECT_EQ(r.violations[1].describe(), "wrong goal: robot 1 ends at (4,1) at step 1, its goal is (4,0)");
}

TEST_F(ValidatorTest, BadMove) {
  Solution s;
  s.paths = {path({{0, 0}, {2, 0}}), path({{4, 0}, {3, 1}}), path({{4, 2}, {0, 2}})};
  // A wrap-around: (4,1) -> (0,2) differs by one cell index but is not adjacent.
  s.paths.push_back(path({{4, 1}, {0, 2}}));
  s.paths[2] = path({{3, 2}, {3, 2}});
  const auto r = check(s);
  ASSERT_EQ(kinds(r), "bad_move;bad_move;bad_move;");
  EXPECT_EQ(r.violations[0].describe(), "bad move at step 1: robot 0 jumps from (0,0) to (2,0)");
  EXPECT_EQ(r.violations[1].robot, 1);
  EXPECT_EQ(r.violations[2].robot, 3);
}

TEST_F(ValidatorTest, BlockedCell) {
  Solution s;
  s.paths = {path({{1, 0}, {1, 1}, {2, 1}})};
  const auto r = check(s);
  ASSERT_EQ(kinds(r), "blocked_cell;");
  EXPECT_EQ(r.violations[0].step, 1);
  EXPECT_EQ(r.violations[0].cell, (Point{1, 1}));
  EXPECT_EQ(r.violations[0].describe(), "blocked cell at step 1: robot 0 on (1,1)");
  Solution outside;
  outside.paths = {{c(0, 0), 99}};
  const auto o = validate_solution(g, Instance{{c(0, 0)}, {c(0, 0)}}, outside);
  EXPECT_EQ(kinds(o), "blocked_cell;wrong_goal;");
}

TEST_F(ValidatorTest, VertexConflict) {
  Solution s;
  s.paths = {path({{0, 0}, {1, 0}, {2, 0}}), path({{2, 0}, {2, 0}, {3, 0}}),
             path({{3, 1}, {2, 1}, {2, 0}, {2, 1}})};
  const auto r = check(s);
  // Step 2: robot 0 arrives on (2,0) as robot 2 does.
  ASSERT_EQ(kinds(r), "vertex_conflict;");
  EXPECT_EQ(r.violations[0].step, 2);
  EXPECT_EQ(r.violations[0].robot, 0);
  EXPECT_EQ(r.violations[0].other, 2);
  EXPECT_EQ(r.violations[0].describe(), "vertex conflict at step 2: robots 0 and 2 both at (2,0)");
}

TEST_F(ValidatorTest, StayingOnTheGoalStillOccupiesIt) {
  Solution s;  // robot 0 parks on (2,0) at step 2; robot 1 runs through it at step 3
  s.paths = {path({{0, 0}, {1, 0}, {2, 0}}), path({{4, 0}, {4, 0}, {4, 0}, {3, 0}, {2, 0}, {2, 1}})};
  const auto stay = check(s, Variant::kStay);
  ASSERT_EQ(kinds(stay), "vertex_conflict;");
  EXPECT_EQ(stay.violations[0].step, 4);
  // Under vanish robot 0 is gone after step 2 and the plan is valid.
  const auto vanish = check(s, Variant::kVanish);
  EXPECT_TRUE(vanish.valid) << kinds(vanish);
  EXPECT_EQ(vanish.soc, 2 + 5);
  EXPECT_EQ(vanish.makespan, 5);
}

TEST_F(ValidatorTest, SwapConflict) {
  Solution s;
  s.paths = {path({{2, 2}, {3, 2}, {4, 2}}), path({{4, 2}, {4, 2}, {3, 2}})};
  const auto r = check(s);
  ASSERT_EQ(kinds(r), "swap_conflict;");
  EXPECT_EQ(r.violations[0].step, 2);
  EXPECT_EQ(r.violations[0].describe(), "swap conflict at step 2: robots 0 and 1 swap (3,2) and (4,2)");
  // The same exchange in the other robot order is found once too.
  std::swap(s.paths[0], s.paths[1]);
  EXPECT_EQ(kinds(check(s)), "swap_conflict;");
}

TEST_F(ValidatorTest, VanishingRobotStillOccupiesItsLastStep) {
  Solution s;  // robot 0 reaches (3,0) at step 1 while robot 1 leaves it for (2,0): a swap
  s.paths = {path({{2, 0}, {3, 0}}), path({{3, 0}, {2, 0}, {2, 1}})};
  EXPECT_EQ(kinds(check(s, Variant::kStay)), "swap_conflict;");
  EXPECT_EQ(kinds(check(s, Variant::kVanish)), "swap_conflict;");
  // One step later robot 0 is gone and (3,0) is free again.
  s.paths[1] = path({{4, 0}, {4, 1}, {4, 0}, {3, 0}, {3, 1}});
  EXPECT_EQ(kinds(check(s, Variant::kStay)), "vertex_conflict;");
  EXPECT_TRUE(check(s, Variant::kVanish).valid);
}

TEST_F(ValidatorTest, VanishingRobotLeavesTheStepItFirstReachesItsGoal) {
  Solution s;  // robot 0 reaches its goal (2,0) at step 2, drives on to (3,0) and comes back
  s.paths = {path({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {2, 0}})};
  EXPECT_TRUE(check(s, Variant::kStay).valid);
  const auto r = check(s, Variant::kVanish);
  ASSERT_EQ(kinds(r), "past_goal;");
  EXPECT_EQ(r.violations[0].step, 2);
  EXPECT_EQ(
      r.violations[0].describe(),
      "past its goal at step 2: robot 0 reaches its goal (2,0) but its path goes on (vanish: it leaves the "
      "floor then)");
  // Waiting on the goal is staying on the floor too; a path of its start alone is a robot that
  // starts on its goal and leaves at once.
  s.paths = {path({{0, 0}, {1, 0}, {1, 0}}), path({{4, 2}})};
  EXPECT_EQ(kinds(check(s, Variant::kVanish)), "past_goal;");
  s.paths[0].pop_back();
  EXPECT_TRUE(check(s, Variant::kVanish).valid);
}

TEST_F(ValidatorTest, StopsAtMaxViolations) {
  Solution s;
  for (int x = 0; x < 5; ++x) s.paths.push_back(path({{x, 0}, {x, 2}}));
  Solution copy = s;
  const Instance inst = instance_of(s);
  ValidationOptions opt;
  opt.max_violations = 3;
  EXPECT_EQ(validate_solution(g, inst, copy, opt).violations.size(), 3u);
  opt.max_violations = 0;
  // Five jumps, robot 1 also lands on... (1,2) which is free: five bad moves.
  EXPECT_EQ(kinds(validate_solution(g, inst, copy, opt)), "bad_move;bad_move;bad_move;bad_move;bad_move;");
}

}  // namespace
}  // namespace tracs
