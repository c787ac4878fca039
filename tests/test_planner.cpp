// solve(): the whole pipeline on generated warehouses, checked by the independent validator
// and along the graph's allowed moves; metrics against their definitions (SPEC §2).
#include <gtest/gtest.h>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"
#include "tracs/planner.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/validator.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs {
namespace {

using testutil::small_warehouse;

void expect_valid(const BuiltGraph& bg, const Instance& inst, const PlanResult& res) {
  testutil::expect_valid_plan(bg.graph, inst, res.solution);
}

// SPEC 2's contention events read from a plan: steps a robot waits while a move is still ahead
// of it (scanned from the end, so the final waits on the goal never count).
std::int64_t waits_before_last_move(const Solution& s) {
  std::int64_t n = 0;
  for (const auto& p : s.paths) {
    bool moves_later = false;
    for (std::size_t t = p.size(); t-- > 1;) {
      if (p[t] != p[t - 1])
        moves_later = true;
      else if (moves_later)
        ++n;
    }
  }
  return n;
}

TEST(Planner, SolvesBothVariantsWithConsistentMetrics) {
  const Grid grid = small_warehouse();
  const BuiltGraph bg = build_routing_graph(grid);
  const Instance inst = random_instance(grid, 40, 7);
  for (Variant v : {Variant::kStay, Variant::kVanish}) {
    PlanOptions opt;
    opt.variant = v;
    const PlanResult res = solve(bg, inst, opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << to_string(v) << ": " << res.message;
    expect_valid(bg, inst, res);
    const PlanMetrics& m = res.metrics;
    EXPECT_EQ(m.success_rate, 1.0);
    EXPECT_TRUE(m.validated);
    std::int64_t flow = 0, makespan = 0, lb = 0, visits = 0;
    std::size_t sampled = 0;
    for (std::size_t i = 0; i < inst.size(); ++i) {
      flow += res.finish[i];
      makespan = std::max(makespan, res.finish[i]);
      const int d = bfs_distances(grid, inst.starts[i])[inst.goals[i]];
      lb += d;
      sampled += d > 0;
      const auto& p = res.solution.paths[i];
      for (std::size_t t = 1; t < p.size(); ++t) visits += p[t] != p[t - 1];
    }
    EXPECT_EQ(m.flowtime, flow);
    EXPECT_EQ(m.makespan, makespan);
    EXPECT_EQ(m.lower_bound, lb);
    EXPECT_EQ(m.cell_visits, visits);
    EXPECT_EQ(m.contention_events, waits_before_last_move(res.solution));
    // A plan the scheduler made alone: its own count of holds is the same number.
    if (!m.finisher.used && !m.staging.used && !m.prioritized.used && !m.parking.used) {
      EXPECT_EQ(m.contention_events, m.scheduler.contention_events) << to_string(v);
    }
    EXPECT_GE(m.flowtime, m.lower_bound);
    std::size_t counted = 0;
    for (const auto& q : m.path_quality) {
      counted += q.count;
      if (q.count > 0) {
        EXPECT_GE(q.p5, 1.0);  // no route beats the undirected BFS distance
        EXPECT_LE(q.p5, q.median);
        EXPECT_LE(q.median, q.p95);
      }
    }
    EXPECT_EQ(counted, sampled);
    const nlohmann::json j = metrics_to_json(m);
    EXPECT_EQ(j["flowtime"].get<std::int64_t>(), flow);
    EXPECT_TRUE(j["path_quality"].contains("100+"));
  }
}

// A staged plan comes from no single scheduler run, yet its robots wait, in their holding cells
// above all: the metric counts those waits from the plan.
TEST(Planner, ContentionEventsOfAStagedPlanAreReadFromThePlan) {
  // warehouse-10-20-10-2-1, random-1, N = 1000: staging goes first.
  const testutil::DenseFleet fleet = testutil::dense_fleet();
  const auto& [inst, bg] = fleet.data;
  const PlanResult& res = fleet.plain;
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid(bg, inst, res);
  ASSERT_TRUE(res.metrics.staging.used);
  ASSERT_EQ(res.metrics.staging.status, PlanStatus::kSolved);
  EXPECT_GT(res.metrics.contention_events, 0);
  EXPECT_EQ(res.metrics.contention_events, waits_before_last_move(res.solution));
}

TEST(Planner, DeterministicForAnyThreadCount) {
  const Grid grid = small_warehouse();
  const BuiltGraph bg = build_routing_graph(grid);
  const Instance inst = random_instance(grid, 30, 3);
  PlanOptions a;
  PlanOptions b;
  b.router.threads = 2;
  const PlanResult ra = solve(bg, inst, a);
  const PlanResult rb = solve(bg, inst, b);
  ASSERT_EQ(ra.status, PlanStatus::kSolved) << ra.message;
  EXPECT_EQ(ra.solution.paths, rb.solution.paths);
}

// Stress seed 154 (tests/data/stress-154.*): a 12x11 warehouse of one-way rings, 14 robots, goals
// on the rings. Every attempt but prioritized planning (scheduler runs, safe parking, their
// finishing searches) leaves robots unfinished; the search from the starts, bounded by memory
// and not by nodes, solves it.
TEST(Planner, LastSearchFromTheStartsSolvesWhatTheAttemptsLeave) {
  const auto [inst, bg] = testutil::data_instance("stress-154.map", "stress-154.scen", 14);
  PlanOptions opt;
  opt.time_limit_s = 120;
  opt.prioritize = false;  // it solves this seed (test_prioritized.cpp has its own)
  // PIBT's swap rule lets the finishing search solve this seed (test below); without it only
  // the last search does.
  opt.lacam.swap = false;
  opt.lacam.restart = 0;  // nor its restarts: this test needs finishing searches that fail
  opt.last_search = false;
  opt.polish.above = 0;  // the search's own plan (PolishOptions)
  const PlanResult without = solve(bg, inst, opt);
  EXPECT_EQ(without.status, PlanStatus::kNoProgress) << without.message;
  EXPECT_FALSE(without.metrics.last_search.used);

  opt.last_search = true;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid(bg, inst, res);
  EXPECT_TRUE(res.metrics.validated);
  EXPECT_TRUE(res.metrics.last_search.used);
  EXPECT_EQ(res.metrics.last_search.status, PlanStatus::kSolved);
  // More configurations than the finishing searches may keep, and a plan longer than the
  // automatic step limit (64 x (12 + 11) + 1000), which this search does not have.
  EXPECT_GT(res.metrics.last_search.stats.nodes, opt.lacam.max_nodes);
  EXPECT_GT(res.metrics.makespan, 64 * (12 + 11) + 1000);
  EXPECT_EQ(res.metrics.last_search.steps, res.metrics.makespan);

  // A step limit the caller sets holds for it too (the automatic one, set by hand).
  opt.max_steps = 64 * (12 + 11) + 1000;
  opt.last_search_memory_mb = 32;  // it ends at the memory bound: keep that short
  const PlanResult capped = solve(bg, inst, opt);
  EXPECT_NE(capped.status, PlanStatus::kSolved);
  EXPECT_TRUE(capped.metrics.last_search.used);

  // Its memory bound is its own: 1 MB stops it short of a plan, however much the finishing
  // searches may use.
  opt.max_steps = 0;
  opt.last_search_memory_mb = 1;
  opt.lacam.max_memory_mb = 4096;
  const PlanResult tiny = solve(bg, inst, opt);
  EXPECT_NE(tiny.status, PlanStatus::kSolved);
  EXPECT_TRUE(tiny.metrics.last_search.used);
  EXPECT_LT(tiny.metrics.last_search.stats.nodes, res.metrics.last_search.stats.nodes);
}

// Roughened stress seed 4797 (tests/data/stress-4797.*): 36 robots, 19.7% of the free cells of
// a 63x7 map whose two long one-way lanes are joined by narrow pockets. Every attempt ends
// unsolved, and so does the search from the starts (1.8 million configurations in 1 GB); the
// best attempt's finishing search stops on its node bound with one robot short, and gone on
// past it, bounded by memory, it brings that robot home.
TEST(Planner, FinishingSearchGoesOnPastItsNodeBound) {
  const auto [inst, bg] = testutil::data_instance("stress-4797.map", "stress-4797.scen", 36);
  PlanOptions opt;
  opt.time_limit_s = 120;
  opt.last_search = false;
  opt.continue_search = false;
  // With its restarts (the default) the first finishing search solves this seed, each stage
  // within its node bound, with a shorter plan than the search gone on past it (below).
  const PlanResult restarted = solve(bg, inst, opt);
  ASSERT_EQ(restarted.status, PlanStatus::kSolved) << restarted.message;
  expect_valid(bg, inst, restarted);
  EXPECT_EQ(restarted.metrics.finisher.status, PlanStatus::kSolved);
  EXPECT_FALSE(restarted.metrics.continued_search.used);  // no stage needed more nodes

  opt.lacam.restart = 0;  // the depth-first search alone: it leaves one robot
  const PlanResult without = solve(bg, inst, opt);
  ASSERT_EQ(without.status, PlanStatus::kNoProgress) << without.message;
  EXPECT_TRUE(without.metrics.finisher.used);
  EXPECT_EQ(without.metrics.finisher.status, PlanStatus::kNoProgress);
  EXPECT_FALSE(without.metrics.continued_search.used);
  EXPECT_NEAR(without.metrics.success_rate, 35.0 / 36, 1e-9);

  opt.continue_search = true;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid(bg, inst, res);
  const FinishReport& c = res.metrics.continued_search;
  EXPECT_TRUE(c.used);
  EXPECT_EQ(c.status, PlanStatus::kSolved);
  EXPECT_EQ(c.unfinished, 1u);
  EXPECT_GT(c.stats.nodes, opt.lacam.max_nodes);
  // It starts where the stages that succeeded left the plan.
  EXPECT_GT(c.from_step, without.metrics.finisher.from_step);
  EXPECT_FALSE(res.metrics.last_search.used);
  EXPECT_LT(restarted.metrics.flowtime, res.metrics.flowtime);
}

TEST(Planner, SwapRuleLetsTheFinishingSearchSolveStressSeed154) {
  // The same seed as above: with PIBT's swap rule the search that finishes the scheduler's run
  // solves it, within its node bound and the automatic step limit; no last search is needed.
  const auto [inst, bg] = testutil::data_instance("stress-154.map", "stress-154.scen", 14);
  PlanOptions opt;
  opt.time_limit_s = 120;
  opt.last_search = false;
  opt.lacam.restart = 0;  // the search as the test above has it
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid(bg, inst, res);
  EXPECT_TRUE(res.metrics.finisher.used);
  EXPECT_LE(res.metrics.finisher.stats.nodes, opt.lacam.max_nodes);
  EXPECT_LE(res.metrics.makespan, 64 * (12 + 11) + 1000);
}

TEST(Planner, StatusNamesAreStable) {
  EXPECT_EQ(to_string(PlanStatus::kSolved), "solved");
  EXPECT_EQ(to_string(PlanStatus::kTimeLimit), "time_limit");
  EXPECT_EQ(to_string(PlanStatus::kNoProgress), "no_progress");
  EXPECT_EQ(to_string(PlanStatus::kStepLimit), "step_limit");
}

}  // namespace
}  // namespace tracs
