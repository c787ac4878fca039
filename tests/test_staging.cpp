// Staging through holding cells (staging.hpp) and plan compression (plan_compression.hpp).
// Every plan goes through the validator and check_plan (conflicts, allowed moves).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "planner_test_util.hpp"
#include "scheduler_test_util.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/map_io.hpp"
#include "tracs/plan_compression.hpp"
#include "tracs/planner.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/staging.hpp"
#include "tracs/validator.hpp"
#include "tracs/warehouse_generator.hpp"
#include "trap_maps.hpp"

namespace tracs {
namespace {

using testutil::at;

using testutil::expect_valid_plan;

Grid small_warehouse() { return testutil::small_warehouse(6); }

// Without the holding cells, every other free cell stays strongly connected under the moves.
void expect_rest_connected(const Grid& grid, const RoutingGraph& graph, const std::vector<Cell>& holding) {
  std::vector<std::uint8_t> free(grid.size(), 0), moves = graph.move_mask();
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) free[c] = grid.is_free(c);
  for (Cell h : holding) {
    free[h] = 0;
    moves[h] = 0;
  }
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d != kNoCell && !free[d]) moves[c] &= static_cast<std::uint8_t>(~m);
    }
  }
  const Grid rest(grid.width(), grid.height(), free);
  EXPECT_EQ(strong_components(rest, moves).count, 1);
}

TEST(Staging, HoldingCellsAreOpenAndLeaveTheRestStronglyConnected) {
  const Grid grid = small_warehouse();
  const BuiltGraph bg = build_routing_graph(grid);
  const std::vector<Cell> holding = holding_cells(bg.graph, 3);
  ASSERT_GT(holding.size(), 20u);
  for (Cell h : holding) {
    const Point p = grid.point(h);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx)
        EXPECT_TRUE(grid.is_free(Point{p.x + dx, p.y + dy})) << p.x << "," << p.y;
    }
  }
  expect_rest_connected(grid, bg.graph, holding);
  // No 3x3 open block at all: no holding cells.
  EXPECT_TRUE(holding_cells(testutil::Ring().graph, 3).empty());
}

TEST(Staging, MiddleLanesOfThreeWideCrossAislesHoldRobots) {
  // No open areas; cross aisles three cells wide (as on the 207x457 and 307x927 presets). Every
  // middle-lane cell beside the shelves holds a robot, also those on the lattice's street rows.
  const WarehouseLayout l{.shelf_length = 6,
                          .cross_aisle_width = 3,
                          .block_rows = 6,
                          .block_cols = 4,
                          .workstation_left = 0,
                          .workstation_right = 0};
  const Grid grid = generate_warehouse(l);
  const BuiltGraph bg = build_routing_graph(grid);
  const std::vector<Cell> holding = holding_cells(bg.graph, 3);
  ASSERT_TRUE(std::is_sorted(holding.begin(), holding.end()));
  EXPECT_EQ(std::adjacent_find(holding.begin(), holding.end()), holding.end());  // no cell twice
  std::size_t middle = 0;
  for (int b = 0; b + 1 < l.block_cols; ++b) {
    const int x = 1 + l.border + (b + 1) * l.shelf_length + b * l.cross_aisle_width + 1;
    for (int r = 0; r < l.block_rows; ++r) {
      for (int d = 0; d < l.shelf_depth; ++d) {
        const Cell c = grid.cell({x, 1 + l.border + r * (l.shelf_depth + l.aisle_width) + d});
        EXPECT_TRUE(std::binary_search(holding.begin(), holding.end(), c)) << cell_text(grid, c);
        ++middle;
      }
    }
  }
  expect_rest_connected(grid, bg.graph, holding);
  // A fleet of that many robots (above first_density) is staged through them, validly.
  const Instance inst = random_instance(grid, middle, 3);
  const PlanResult res = solve(bg, inst, PlanOptions{});
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_TRUE(res.metrics.staging.used);
  EXPECT_EQ(res.metrics.staging.status, PlanStatus::kSolved);
  EXPECT_GE(res.metrics.staging.holding_cells, middle);
}

TEST(Staging, AWiderLatticeHoldsMoreAndLeavesTheRestConnected) {
  const Grid grid = testutil::small_warehouse(12);
  const BuiltGraph bg = build_routing_graph(grid);
  const std::vector<Cell> narrow = holding_cells(bg.graph, 3);
  const std::vector<Cell> wide = holding_cells(bg.graph, 3, 5);
  EXPECT_GT(wide.size(), narrow.size());
  expect_rest_connected(grid, bg.graph, wide);
  EXPECT_EQ(holding_cells(bg.graph, 3, 3), narrow);
}

// With `blocked` taken out: which free cells the largest strongly connected piece of the rest
// reaches, and which reach it; a blocked cell has a way in (out) when one move links it to such
// a cell.
class RestHub {
 public:
  RestHub(const RoutingGraph& graph, const std::vector<std::uint8_t>& blocked) : g_(graph) {
    const Grid& grid = graph.grid();
    std::vector<std::uint8_t> moves = graph.move_mask();
    free_.assign(grid.size(), 0);
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) free_[c] = grid.is_free(c) && !blocked[c];
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      for (Move m : kMoves) {
        const Cell d = grid.step(c, m);
        if (!free_[c] || d == kNoCell || !free_[d]) moves[c] &= static_cast<std::uint8_t>(~m);
      }
    }
    const StrongComponents comp = strong_components(Grid(grid.width(), grid.height(), free_), moves);
    std::vector<int> size(static_cast<std::size_t>(comp.count), 0);
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      if (comp.label[c] >= 0) ++size[static_cast<std::size_t>(comp.label[c])];
    }
    const auto hub = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    for (const bool in : {true, false}) {
      std::vector<std::uint8_t>& seen = in ? reached_ : reaching_;
      seen.assign(grid.size(), 0);
      std::vector<Cell> queue;
      for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
        if (comp.label[c] == hub) seen[c] = 1, queue.push_back(c);
      }
      for (std::size_t k = 0; k < queue.size(); ++k) {
        for (Move m : kMoves) {
          const Cell d = grid.step(queue[k], m);
          if (d == kNoCell || seen[d] || !(in ? moves[queue[k]] & m : moves[d] & opposite(m))) continue;
          seen[d] = 1;
          queue.push_back(d);
        }
      }
    }
  }
  bool way(Cell c, bool in) const {
    if (free_[c]) return (in ? reached_[c] : reaching_[c]) != 0;
    for (Move m : kMoves) {
      const Cell d = g_.grid().step(c, m);
      if (d == kNoCell || !free_[d]) continue;
      if (in ? reached_[d] && (g_.moves(d) & opposite(m)) : reaching_[d] && (g_.moves(c) & m)) return true;
    }
    return false;
  }

 private:
  const RoutingGraph& g_;
  std::vector<std::uint8_t> free_, reached_, reaching_;
};

// Robots beyond the holding cells: assign_holding() with holding in place. Checks that every
// robot has a cell of its own, the lattice's or its goal or start or a spare cell, as few as
// needed beyond the lattice, and that no way the lattice leaves is lost, also into and out of
// each spare cell; that solve() plans through them validly. Returns how many robots beyond the
// lattice hold a spare cell and how many their start (not also their goal).
struct HeldCounts {
  std::size_t spare = 0, starts = 0;
};

HeldCounts expect_held_in_place(const BuiltGraph& bg, const std::vector<Cell>& holding, const Instance& inst,
                                bool default_order = true) {
  const Grid& grid = bg.graph.grid();
  EXPECT_TRUE(assign_holding(bg.graph, holding, inst, Termination(0, 0)).empty());  // too few cells
  const std::vector<Cell> assigned = assign_holding(bg.graph, holding, inst, Termination(0, 0), true);
  EXPECT_EQ(assigned.size(), inst.size());
  if (assigned.size() != inst.size()) return {};
  std::vector<std::uint8_t> blocked(grid.size(), 0), is_holding(grid.size(), 0);
  for (const Cell h : holding) blocked[h] = is_holding[h] = 1;
  std::size_t held = 0, starts = 0;
  std::vector<Cell> spare;
  std::vector<std::uint8_t> holds_start(inst.size(), 0), holds_goal(inst.size(), 0);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const Cell c = assigned[i];
    if (is_holding[c]) continue;
    EXPECT_FALSE(blocked[c]) << "twice: " << cell_text(grid, c);
    blocked[c] = 1;
    ++held;
    holds_goal[i] = c == inst.goals[i];
    holds_start[i] = c == inst.starts[i] && !holds_goal[i];
    if (!holds_goal[i] && !holds_start[i]) spare.push_back(c);
    starts += holds_start[i];
  }
  std::vector<Cell> sorted = assigned;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());  // one robot per cell
  EXPECT_EQ(inst.size() - held, holding.size());  // no more beyond the lattice than needed
  // No way the lattice leaves is lost in the half that needs it. The second half (held starts
  // free again): into and out of each holding cell (some are entered only through their
  // block's others), out of each start, into each goal, into and out of each spare cell. The
  // first half (every held cell blocked): into each holding cell, spare cell and held goal, out
  // of each start that is not held.
  std::vector<std::uint8_t> only_holding(grid.size(), 0), second(blocked);
  for (const Cell h : holding) only_holding[h] = 1;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (holds_start[i]) second[inst.starts[i]] = 0;
  }
  const RestHub before(bg.graph, only_holding), first_half(bg.graph, blocked), after(bg.graph, second);
  std::size_t kept = 0;
  const auto expect_kept = [&](const RestHub& half, Cell c, bool in) {
    if (!before.way(c, in)) return;
    ++kept;
    EXPECT_TRUE(half.way(c, in)) << cell_text(grid, c) << (in ? " in" : " out")
                                 << (&half == &after ? " (second half)" : " (first half)");
  };
  for (const Cell h : holding) expect_kept(after, h, true), expect_kept(after, h, false);
  for (const Cell h : holding) expect_kept(first_half, h, true);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    expect_kept(after, inst.starts[i], false), expect_kept(after, inst.goals[i], true);
    if (!holds_start[i]) expect_kept(first_half, inst.starts[i], false);
    if (holds_goal[i]) expect_kept(first_half, inst.goals[i], true);
  }
  EXPECT_GT(kept, 2 * inst.size());
  for (const Cell c : spare) {
    EXPECT_TRUE(after.way(c, true) && after.way(c, false)) << cell_text(grid, c);
    EXPECT_TRUE(first_half.way(c, true)) << cell_text(grid, c) << " (first half)";
  }

  // The plan goes through them (robots holding their goal or start sit out a half), validly;
  // staging first, as the fleet is dense.
  PlanOptions opt;
  opt.time_limit_s = 60;
  opt.staging.first_beyond_lattice_from = 1;
  const PlanResult res = solve(bg, inst, opt);
  EXPECT_EQ(res.status, PlanStatus::kSolved) << res.message;
  if (res.status == PlanStatus::kSolved) expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_TRUE(res.metrics.staging.used);
  EXPECT_EQ(res.metrics.staging.status, PlanStatus::kSolved);
  EXPECT_EQ(res.metrics.staging.held_goals + res.metrics.staging.held_starts + spare.size(), held);
  // By default staging beyond the lattice comes after the scheduler and prioritized planning.
  if (!default_order) return {spare.size(), starts};
  const PlanResult later = solve(bg, inst, PlanOptions{});
  EXPECT_EQ(later.status, PlanStatus::kSolved) << later.message;
  if (later.status == PlanStatus::kSolved) expect_valid_plan(bg.graph, inst, later.solution);
  if (later.metrics.staging.used) {
    EXPECT_GE(later.metrics.attempts, 3);
  }
  return {spare.size(), starts};
}

TEST(Staging, RobotsHoldTheirGoalASpareCellOrTheirStartWhenTheHoldingCellsAreTooFew) {
  const Grid grid = small_warehouse();
  const BuiltGraph bg = build_routing_graph(grid);
  const std::vector<Cell> holding = holding_cells(bg.graph, 3);
  // A few more robots than holding cells: goals, then a spare cell, and no start (a held start
  // would be blocked through the whole first half).
  HeldCounts few = expect_held_in_place(bg, holding, random_instance(grid, holding.size() + 8, 7));
  EXPECT_GT(few.spare, 0U);
  EXPECT_EQ(few.starts, 0U);
  few = expect_held_in_place(bg, holding, random_instance(grid, holding.size() + 14, 7));
  EXPECT_GT(few.spare, 0U);
  EXPECT_EQ(few.starts, 0U);
  // Sixteen more on another fleet: the spare cells that cut no way run out, and robots hold
  // their start as well.
  const HeldCounts many = expect_held_in_place(bg, holding, random_instance(grid, holding.size() + 16, 10));
  EXPECT_GT(many.spare, 0U);
  EXPECT_GT(many.starts, 0U);
}

// Stress seed 925 (tests/data/stress-925.*, irregular): 213 robots on a 70x35 map whose shelf
// rows are full of one-cell pockets, and no lattice cell. Counting a held start as blocked in
// both halves, the cells that cut nothing fell one short (135 robots, 134 spare cells) and no
// attempt solved it in 10 s; a held start is blocked only while the first half needs its ways.
TEST(Staging, HeldStartsAreCheckedForTheFirstHalfOnly) {
  const auto [inst, bg] = testutil::data_instance("stress-925.map", "stress-925.scen", 213);
  const std::vector<Cell> holding = holding_cells(bg.graph, 3);
  EXPECT_TRUE(holding.empty());
  // The default order (prioritized planning first here) takes seconds: staging alone.
  const HeldCounts held = expect_held_in_place(bg, holding, inst, false);
  EXPECT_GT(held.starts, 0U);
  EXPECT_GT(held.spare, 0U);
}

// The robot whose goal lies farthest from every holding cell chooses first. A corridor with
// holding cells at x = 0 and x = 4: robot 1's goal (x = 9) is 5 moves from the nearer one,
// robot 0's (x = 3) 1 move; in robot order robot 0 would take x = 4 and robot 1 walk 9 moves
// back. A second fleet checks that robots at the same distance choose in robot order.
TEST(Staging, TheRobotWhoseGoalIsFarthestFromTheHoldingCellsChoosesFirst) {
  const Grid grid = testutil::grid_from({".........."});
  const RoutingGraph graph = RoutingGraph::from_moves(
      grid, moves_between(grid, std::vector<std::uint8_t>(grid.size(), kAllMoves), grid.free_mask()));
  const auto x = [&](int v) { return at(grid, v, 0); };
  const std::vector<Cell> two = {x(0), x(4)};
  const Instance inst{{x(1), x(8)}, {x(3), x(9)}};
  EXPECT_EQ(assign_holding(graph, two, inst, Termination(0, 0)), (std::vector<Cell>{x(0), x(4)}));
  const std::vector<Cell> three = {x(0), x(4), x(7)};
  // Robot 0's goal x = 3 and robot 1's x = 5 are both 1 move from x = 4; robot 2's x = 9 is 2
  // from x = 7 and chooses first, then robots 0 and 1 in robot order.
  const Instance tie{{x(1), x(2), x(6)}, {x(3), x(5), x(9)}};
  EXPECT_EQ(assign_holding(graph, three, tie, Termination(0, 0)), (std::vector<Cell>{x(4), x(0), x(7)}));
}

TEST(Staging, ReversedGraphTurnsEveryMoveRound) {
  const Grid grid = small_warehouse();
  const BuiltGraph bg = build_routing_graph(grid);
  const RoutingGraph rev = reversed_graph(bg.graph);
  std::size_t links = 0;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d == kNoCell || !grid.is_free(c) || !grid.is_free(d)) continue;
      EXPECT_EQ(rev.allows(c, d), bg.graph.allows(d, c));
      links += bg.graph.allows(c, d);
    }
  }
  EXPECT_GT(links, grid.free_count());
}

TEST(Staging, JoinHalvesPlaysTheBackwardHalfInReverse) {
  // Robot 0: forward 1 -> 2 (2 steps of forward makespan 3), backward 9 -> 2 in 1 move.
  // Robot 1: forward 5 -> 6 -> 7, backward 7 (already its goal) of backward makespan 2.
  const std::vector<std::vector<Cell>> forward = {{1, 2}, {5, 6, 7}};
  const std::vector<std::vector<Cell>> backward = {{9, 8, 2}, {7}};
  const auto joined = join_halves(forward, backward);
  EXPECT_EQ(joined[0], (std::vector<Cell>{1, 2, 2, 8, 9}));
  EXPECT_EQ(joined[1], (std::vector<Cell>{5, 6, 7}));
}

TEST(PlanCompression, DropsWaitsButKeepsTheOrderOfVisits) {
  // A one-way lane 0 -> 1 -> 2 -> 3. Robot 0 passes cell 2 at step 4; robot 1 waits at 1 and
  // follows it to 2. Compressed, robot 0 goes at once, robot 1 follows one step behind and
  // never enters 2 before robot 0 has left it.
  const Grid grid = testutil::grid_from({"...."});
  const Cell c0 = at(grid, 0, 0), c1 = at(grid, 1, 0), c2 = at(grid, 2, 0), c3 = at(grid, 3, 0);
  std::vector<std::vector<Cell>> paths = {{c2, c2, c2, c2, c3}, {c1, c1, c1, c1, c1, c2}};
  ASSERT_TRUE(compress_plan(paths));
  EXPECT_EQ(paths[0], (std::vector<Cell>{c2, c3}));
  EXPECT_EQ(paths[1], (std::vector<Cell>{c1, c2}));
  // Robot 1 enters 1 and 2 after robot 0 in the original: compressed, it follows it.
  paths = {{c1, c2, c3}, {c0, c0, c0, c1, c2}};
  ASSERT_TRUE(compress_plan(paths));
  EXPECT_EQ(paths[0], (std::vector<Cell>{c1, c2, c3}));
  EXPECT_EQ(paths[1], (std::vector<Cell>{c0, c1, c2}));
}

TEST(PlanCompression, KeepsARotationTogether) {
  // A full one-way ring rotates once after waiting two steps. Every robot needs the cell ahead,
  // which its robot leaves in the same step: the rotation moves as one, at step 0.
  testutil::Ring ring;
  const std::vector<Cell>& r = ring.cells;
  const std::size_t n = r.size();
  std::vector<std::vector<Cell>> paths(n);
  for (std::size_t i = 0; i < n; ++i) paths[i] = {r[i], r[i], r[i], r[(i + 1) % n]};
  ASSERT_TRUE(compress_plan(paths));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(paths[i], (std::vector<Cell>{r[i], r[(i + 1) % n]}));
}

TEST(Planner, StagingGoesFirstWhereEachRobotMeetsManyGoalsOnItsWay) {
  // warehouse-10-20-10-2-1, random-1, the density rule off: at N = 1000 a robot is expected to
  // pass 14.1 other robots' goals (17.5% of the free cells times the robots' mean Manhattan
  // distance of 80.3), at N = 400 5.8; StagingOptions::first_crossings is 12.5.
  // The rule holds from StagingOptions::first_crossings_from robots (2,000 by default: it does
  // not apply here then), so that bound is lowered to 1,000 first.
  PlanOptions opt;
  opt.time_limit_s = 300;
  opt.staging.first_density = 0;
  for (const std::size_t from : {std::size_t{1000}, std::size_t{2000}}) {
    opt.staging.first_crossings_from = from;
    for (const std::size_t n : {std::size_t{1000}, std::size_t{400}}) {
      if (from == 2000 && n == 400) continue;
      const auto [inst, bg] =
          testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", n);
      const PlanResult res = solve(bg, inst, opt);
      ASSERT_EQ(res.status, PlanStatus::kSolved) << n << ": " << res.message;
      expect_valid_plan(bg.graph, inst, res.solution);
      EXPECT_NEAR(res.metrics.staging.goals_on_the_way, n == 1000 ? 14.09 : 5.76, 0.01) << n;
      const bool staged_first = res.metrics.staging.used && res.metrics.attempts == 1;
      EXPECT_EQ(staged_first, n == 1000 && from == 1000) << n << " from " << from;
    }
  }
}

TEST(Planner, StagingSolvesDenseStayRunTheSchedulerLeaves) {
  // warehouse-10-20-10-2-1 with 1000 robots (random-1): the scheduler and its finishing search
  // leave robots short of their goals; staging plans through the open areas' holding cells.
  const auto [inst, bg] =
      testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", 1000);
  PlanOptions opt;
  opt.time_limit_s = 300;
  opt.attempts = 2;           // the scheduler and staging
  opt.lacam.max_nodes = 500;  // keep the finishing search of the scheduler's run short
  opt.last_search = false;
  opt.stage = false;
  const PlanResult without = solve(bg, inst, opt);
  EXPECT_EQ(without.status, PlanStatus::kNoProgress) << without.message;
  EXPECT_FALSE(without.metrics.staging.used);
  EXPECT_TRUE(without.metrics.finisher.used);  // no staging to take over: the search ran
  EXPECT_EQ(without.metrics.staging.took_over_from, 0U);

  // 1000 robots on 5,699 free cells is above StagingOptions::first_density: staging goes first.
  opt.stage = true;
  const PlanResult res = solve(bg, inst, opt);
  ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
  expect_valid_plan(bg.graph, inst, res.solution);
  EXPECT_TRUE(res.metrics.validated);
  EXPECT_EQ(res.metrics.attempts, 1);
  EXPECT_TRUE(res.metrics.staging.used);
  EXPECT_EQ(res.metrics.staging.status, PlanStatus::kSolved);
  EXPECT_EQ(res.metrics.staging.took_over_from, 0U);
  EXPECT_GE(res.metrics.staging.holding_cells, inst.size());
  EXPECT_TRUE(res.metrics.staging.compressed);
  EXPECT_DOUBLE_EQ(res.metrics.success_rate, 1.0);
  // Compression never lengthens: the plan is at most the two halves' makespans.
  EXPECT_LE(res.metrics.makespan, res.metrics.staging.forward_steps + res.metrics.staging.backward_steps);

  // Scheduler first: it leaves more robots than its search takes on, so staging takes over at
  // once, and makes the same plan.
  opt.staging.first_density = 0;
  opt.staging.first_crossings = 0;
  const PlanResult second = solve(bg, inst, opt);
  ASSERT_EQ(second.status, PlanStatus::kSolved) << second.message;
  EXPECT_EQ(second.metrics.attempts, 2);
  EXPECT_GT(second.metrics.staging.took_over_from, opt.staging.search_unfinished);
  EXPECT_EQ(second.solution.paths, res.solution.paths);

  // With the take-over off the search runs first; staging still makes the same plan after it.
  opt.staging.search_unfinished = 0;
  const PlanResult searched = solve(bg, inst, opt);
  ASSERT_EQ(searched.status, PlanStatus::kSolved) << searched.message;
  EXPECT_EQ(searched.metrics.staging.took_over_from, 0U);
  EXPECT_EQ(searched.solution.paths, res.solution.paths);
}

TEST(Planner, StagingGoesFirstOnlyInADenseFleet) {
  // warehouse-10-20-10-2-1 (5,699 free cells), random-1: 100 robots (1.8%) are the scheduler's,
  // 500 (8.8%) are above StagingOptions::first_density and staging plans them straight away.
  for (const std::size_t n : {std::size_t{100}, std::size_t{500}}) {
    const auto [inst, bg] =
        testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", n);
    PlanOptions opt;
    opt.time_limit_s = 300;
    const PlanResult res = solve(bg, inst, opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved) << res.message;
    expect_valid_plan(bg.graph, inst, res.solution);
    const bool dense = static_cast<double>(n) >= opt.staging.first_density * 5699;
    EXPECT_EQ(dense, n == 500);
    EXPECT_EQ(res.metrics.staging.used, dense) << n;
    EXPECT_EQ(res.metrics.attempts, 1) << n;
    EXPECT_EQ(res.metrics.routing_ms > 0, !dense) << n;  // no direct routes when staged first
    EXPECT_GT(res.metrics.route_length, 0) << n;
  }
  // warehouse-10-20 has one-cell aisles (43% of its free cells): no scheduler run follows.
  const auto [inst, bg] =
      testutil::data_instance("warehouse-10-20-10-2-1.map", "warehouse-10-20-10-2-1-random-1.scen", 500);
  EXPECT_FALSE(solve(bg, inst, PlanOptions{}).metrics.staging.compared);
}

// The flowtime of the staged plan before the passes (staging alone, no polish, no tail).
std::int64_t staged_raw(const BuiltGraph& bg, const Instance& inst) {
  PlanOptions o;
  o.staging.compare_below = 0;
  o.polish.above = 0;
  o.polish.replan_up_to = 0;
  o.tail.enabled = false;
  return solve(bg, inst, o).metrics.flowtime;
}

TEST(Planner, StagedPlanComparedWithTheSchedulersWhereAislesAreWider) {
  // A warehouse of two-cell aisles and one-cell cross aisles (11% of its free cells in one-cell
  // corridors), 82 robots on 744 free cells (11%): staging goes first by density, then the
  // first scheduler run (StagingOptions::compare_below), and the plan of lower flowtime after
  // the passes is kept. Each must equal the plan of that method alone: staging alone
  // (compare_below = 0) and the scheduler first (first_density = 0). Seed 3 keeps the
  // scheduler's, seed 1 the staged one.
  const Grid grid = generate_warehouse(
      {.aisle_width = 2, .block_rows = 6, .block_cols = 3, .workstation_left = 6, .workstation_right = 6});
  ASSERT_EQ(grid.free_count(), 744u);
  const BuiltGraph bg = build_routing_graph(grid);
  for (const std::uint64_t seed : {1u, 3u}) {
    const Instance inst = random_instance(grid, 82, seed);
    PlanOptions staged_only;
    staged_only.staging.compare_below = 0;
    PlanOptions scheduler_first;
    scheduler_first.staging.first_density = 0;
    const PlanResult both = solve(bg, inst, PlanOptions{});
    const PlanResult staged = solve(bg, inst, staged_only);
    const PlanResult scheduled = solve(bg, inst, scheduler_first);
    for (const PlanResult* r : {&both, &staged, &scheduled}) {
      ASSERT_EQ(r->status, PlanStatus::kSolved) << seed << ": " << r->message;
      expect_valid_plan(bg.graph, inst, r->solution);
    }
    EXPECT_TRUE(staged.metrics.staging.used && !staged.metrics.staging.compared) << seed;
    EXPECT_FALSE(scheduled.metrics.staging.used) << seed;  // the scheduler run alone solved
    ASSERT_TRUE(both.metrics.staging.compared) << seed;
    EXPECT_EQ(both.metrics.staging.compared_flowtime, scheduled.metrics.flowtime) << seed;
    const bool shorter = scheduled.metrics.flowtime < staged.metrics.flowtime;
    EXPECT_EQ(shorter, seed == 3);
    EXPECT_EQ(both.metrics.staging.replaced, shorter) << seed;
    EXPECT_EQ(both.solution.paths, shorter ? scheduled.solution.paths : staged.solution.paths) << seed;
    EXPECT_EQ(both.metrics.route_length,
              shorter ? scheduled.metrics.route_length : staged.metrics.route_length);
    // Under --improve the plans are compared before the phase; the shorter goes to it with the
    // staged plan's first half, which the phase replans from first.
    PlanOptions improving;
    improving.improve = true;
    improving.improvement.time_s = 0;
    improving.improvement.iterations = 20;
    const PlanResult improved = solve(bg, inst, improving);
    ASSERT_EQ(improved.status, PlanStatus::kSolved) << seed << ": " << improved.message;
    expect_valid_plan(bg.graph, inst, improved.solution);
    const StagingReport& st = improved.metrics.staging;
    ASSERT_TRUE(st.compared) << seed;
    EXPECT_TRUE(improved.metrics.improve.replan.used) << seed;
    EXPECT_EQ(improved.metrics.improve.flowtime_before, std::min(st.compared_flowtime, staged_raw(bg, inst)))
        << seed;
    EXPECT_EQ(st.replaced, st.compared_flowtime < staged_raw(bg, inst)) << seed;
    EXPECT_LE(improved.metrics.flowtime, improved.metrics.improve.flowtime_before) << seed;
  }
}

}  // namespace
}  // namespace tracs
