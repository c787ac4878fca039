// Prioritized planning with priority promotion (prioritized_planning.hpp): exact paths on a
// ring, the promotion, its bounds, determinism, and the stress instance it was made for. Every
// plan goes through the independent validator and the graph's allowed moves.
#include <gtest/gtest.h>

#include "planner_test_util.hpp"
#include "tracs/prioritized_planning.hpp"
#include "trap_maps.hpp"

namespace tracs {
namespace {

using testutil::at;

Solution stay(std::vector<std::vector<Cell>> paths) {
  Solution s;
  s.variant = Variant::kStay;
  s.paths = std::move(paths);
  return s;
}

// On the clockwise ring robot 0 parks one cell ahead of its start, right in front of robot 1,
// whose goal is one cell further: planned first, robot 0 walls robot 1 in for good. Promoted,
// robot 1 drives through, and robot 0 must give way: it goes once round the ring.
TEST(Prioritized, PromotesTheRobotThatFoundNoPathAndGetsTheExactPlan) {
  const testutil::Ring ring;
  const auto& c = ring.cells;
  Instance inst;
  inst.starts = {c[1], c[0]};
  inst.goals = {c[2], c[3]};
  std::vector<std::vector<Cell>> paths;
  const PrioritizedReport rep = plan_prioritized(ring.graph, inst, {}, Termination(10, 1000), paths);
  ASSERT_EQ(rep.status, PlanStatus::kSolved);
  EXPECT_EQ(rep.orders, 2u);
  EXPECT_EQ(rep.last_failed, 1);
  EXPECT_EQ(paths[1], (std::vector<Cell>{c[0], c[1], c[2], c[3]}));
  std::vector<Cell> round{c[1]};  // ahead of robot 1 all the way, and back to c[2] behind it
  for (std::size_t k = 2; k < c.size(); ++k) round.push_back(c[k]);
  for (std::size_t k = 0; k <= 2; ++k) round.push_back(c[k]);
  EXPECT_EQ(paths[0], round);
  testutil::expect_valid_plan(ring.graph, inst, stay(paths));
}

// Stress seed 420 (tests/data/stress-420.*): a 53x6 warehouse, one row of shelf blocks between
// two one-way lanes, 21 robots, 16 of them bound for cells of those lanes. Every other attempt
// and the search from the starts leave it unsolved (9 robots short after 15 s).
TEST(Prioritized, SolvesTheStressInstanceTheOtherAttemptsLeave) {
  const auto [inst, bg] = testutil::data_instance("stress-420.map", "stress-420.scen", 21);
  std::vector<std::vector<Cell>> paths;
  const PrioritizedReport rep = plan_prioritized(bg.graph, inst, {}, Termination(60, 2000), paths);
  ASSERT_EQ(rep.status, PlanStatus::kSolved);
  EXPECT_GT(rep.orders, 1u);
  EXPECT_EQ(rep.most_planned, inst.size());
  testutil::expect_valid_plan(bg.graph, inst, stay(paths));

  std::vector<std::vector<Cell>> again;
  plan_prioritized(bg.graph, inst, {}, Termination(60, 2000), again);
  EXPECT_EQ(again, paths);  // the same seed, the same plan
}

TEST(Prioritized, EndsWithEveryRobotAtItsStartWhenABoundStopsIt) {
  const auto [inst, bg] = testutil::data_instance("stress-420.map", "stress-420.scen", 21);
  const auto unmoved = [&](const std::vector<std::vector<Cell>>& paths) {
    ASSERT_EQ(paths.size(), inst.size());
    for (std::size_t i = 0; i < inst.size(); ++i) EXPECT_EQ(paths[i], std::vector<Cell>{inst.starts[i]});
  };
  PrioritizedOptions few;
  few.max_expansions = 50;  // a few searches' worth
  std::vector<std::vector<Cell>> paths;
  PrioritizedReport rep = plan_prioritized(bg.graph, inst, few, Termination(60, 2000), paths);
  EXPECT_EQ(rep.status, PlanStatus::kNoProgress);
  EXPECT_GE(rep.expanded, few.max_expansions);
  EXPECT_LT(rep.most_planned, inst.size());
  unmoved(paths);

  PrioritizedOptions per_cell;  // 1 state per robot and cell: 21 x 132 = 2,772 states in all
  per_cell.per_robot_cell = 1;
  rep = plan_prioritized(bg.graph, inst, per_cell, Termination(60, 2000), paths);
  EXPECT_EQ(rep.status, PlanStatus::kNoProgress);
  EXPECT_GE(rep.expanded, inst.size() * bg.graph.grid().free_count());
  EXPECT_LT(rep.expanded, 2 * inst.size() * bg.graph.grid().free_count());
  unmoved(paths);

  const Termination past(1e-9, 2000);  // the deadline has passed before the first search
  while (!past.time_up()) {
  }
  rep = plan_prioritized(bg.graph, inst, {}, past, paths);
  EXPECT_EQ(rep.status, PlanStatus::kTimeLimit);
  EXPECT_EQ(rep.expanded, 0u);
  unmoved(paths);

  // A step limit below the first robot's distance: it fails alone, and no order can help.
  rep = plan_prioritized(bg.graph, inst, {}, Termination(60, 3), paths);
  EXPECT_EQ(rep.status, PlanStatus::kNoProgress);
  EXPECT_EQ(rep.most_planned, 0u);
  EXPECT_EQ(rep.orders, 1u);
  unmoved(paths);
}

// Stress seed 1221 (tests/data/stress-1221.*, 29x9, 19 robots, a two-way dead-end corridor
// holding 8 goals): no order is found, and the attempt stops at its share of the time left,
// as no_progress, so that the attempts after it keep the rest.
TEST(Prioritized, StopsAtItsShareOfTheTimeLeft) {
  const auto [inst, bg] = testutil::data_instance("stress-1221.map", "stress-1221.scen", 19);
  PrioritizedOptions opt;
  opt.max_expansions = std::size_t{1} << 40;  // only the time bounds it
  opt.per_robot_cell = std::size_t{1} << 20;
  opt.time_share = 0.25;
  const Termination stop(4.0, 2000);
  std::vector<std::vector<Cell>> paths;
  const PrioritizedReport rep = plan_prioritized(bg.graph, inst, opt, stop, paths);
  EXPECT_FALSE(stop.time_up());  // about 1 s of the 4 s used
  EXPECT_EQ(rep.status, PlanStatus::kNoProgress);
  EXPECT_LT(rep.most_planned, inst.size());
  EXPECT_GT(rep.orders, 1u);
  EXPECT_GE(rep.ms, 900.0);
}

// Through solve(): the attempt after staging, switched off by PlanOptions::prioritize.
TEST(Prioritized, IsTheAttemptThatSolvesStressSeed420) {
  const auto [inst, bg] = testutil::data_instance("stress-420.map", "stress-420.scen", 21);
  PlanOptions opt;
  opt.time_limit_s = 120;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_TRUE(res.metrics.validated);
  EXPECT_TRUE(res.metrics.prioritized.used);
  EXPECT_EQ(res.metrics.prioritized.status, PlanStatus::kSolved);
  EXPECT_FALSE(res.metrics.parking.used);
  EXPECT_FALSE(res.metrics.last_search.used);

  opt.prioritize = false;
  opt.last_search = false;
  opt.continue_search = false;
  opt.parking_tries = 1;
  const PlanResult off = solve(bg, inst, opt);
  EXPECT_NE(off.status, PlanStatus::kSolved);
  EXPECT_FALSE(off.metrics.prioritized.used);
  EXPECT_TRUE(off.metrics.parking.used);
  EXPECT_FALSE(off.metrics.continued_search.used);

  // Without prioritized planning and the search from the starts, the best attempt's finishing
  // search gone on past its node bound solves the seed, with a far longer plan (makespan 4,207
  // without the search's restarts, as here; 1,234 with them).
  opt.continue_search = true;
  opt.lacam.restart = 0;
  opt.polish.above = 0;
  const PlanResult on = solve(bg, inst, opt);
  ASSERT_EQ(on.status, PlanStatus::kSolved) << on.message;
  testutil::expect_valid_plan(bg.graph, inst, on.solution);
  EXPECT_TRUE(on.metrics.continued_search.used);
  EXPECT_EQ(on.metrics.continued_search.status, PlanStatus::kSolved);
  EXPECT_GT(on.metrics.continued_search.stats.nodes, opt.lacam.max_nodes);
  EXPECT_FALSE(on.metrics.polish.used);
  EXPECT_GT(on.metrics.makespan, 20 * res.metrics.makespan);

  // The polish (on by default) takes that plan down to about prioritized planning's.
  opt.polish = PolishOptions{};
  const PlanResult polished = solve(bg, inst, opt);
  ASSERT_EQ(polished.status, PlanStatus::kSolved) << polished.message;
  testutil::expect_valid_plan(bg.graph, inst, polished.solution);
  EXPECT_TRUE(polished.metrics.polish.used);
  EXPECT_EQ(polished.metrics.polish.flowtime_before, on.metrics.flowtime);
  EXPECT_LT(polished.metrics.flowtime, 2 * res.metrics.flowtime);
  EXPECT_LT(polished.metrics.makespan, 2 * res.metrics.makespan);
}

}  // namespace
}  // namespace tracs
