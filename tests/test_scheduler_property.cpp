// Randomized property test of the planner: small generated warehouses, both goal variants,
// random rho, headway and k, every other run with the reordering pass and every third with
// the improvement phase. Every run must end (bounded by the step and time limits), every
// solved plan must be valid and follow the allowed moves, and an unsolved run must say why and
// still hand back a conflict-free prefix. At least 90% of the runs must solve.
#include <gtest/gtest.h>

#include <iostream>

#include "scheduler_test_util.hpp"
#include "tracs/planner.hpp"
#include "tracs/rng.hpp"
#include "tracs/validator.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs {
namespace {

TEST(SchedulerProperty, RandomWarehousesGiveValidPlans) {
  Rng rng(20261214);
  int solved = 0;
  int runs = 0;
  for (int trial = 0; trial < 40; ++trial) {
    WarehouseLayout l;
    l.shelf_length = 2 + static_cast<int>(rng.below(6));
    l.shelf_depth = 1 + static_cast<int>(rng.below(2));
    l.aisle_width = 1 + static_cast<int>(rng.below(2));
    l.cross_aisle_width = 1 + static_cast<int>(rng.below(2));
    l.block_rows = 1 + static_cast<int>(rng.below(4));
    l.block_cols = 1 + static_cast<int>(rng.below(4));
    l.border = static_cast<int>(rng.below(2));
    l.workstation_left = static_cast<int>(rng.below(4));
    l.workstation_right = static_cast<int>(rng.below(4));
    const Grid grid = generate_warehouse(l);
    const BuiltGraph bg = build_routing_graph(grid);
    if (!bg.report.strongly_connected || grid.free_count() < 16) continue;
    const auto free = static_cast<std::uint64_t>(grid.free_count());
    const std::size_t n = 1 + rng.below(std::max<std::uint64_t>(1, free / 8));
    const Instance inst = random_instance(grid, n, rng.next());
    PlanOptions opt;
    opt.variant = rng.below(2) == 0 ? Variant::kStay : Variant::kVanish;
    opt.rho = 0.1 + 0.9 * rng.uniform();
    opt.headway = static_cast<int>(rng.below(4));
    opt.router.k = 1 + static_cast<int>(rng.below(4));
    opt.time_limit_s = 10;
    opt.reorder = trial % 2 == 1;  // from the trial, not the stream: the same instances as before
    if (trial % 3 == 2) {          // likewise: improvement, bounded by iterations (deterministic)
      opt.improve = true;
      opt.improvement.time_s = 0;
      opt.improvement.iterations = 30;
      opt.improvement.seed = static_cast<std::uint64_t>(trial);
    }
    const PlanResult res = solve(bg, inst, opt);
    ++runs;
    const bool ok = res.status == PlanStatus::kSolved;
    solved += ok;
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << " " << grid.width() << "x" << grid.height() << " n=" << n << " "
                 << to_string(opt.variant) << " rho=" << opt.rho << " headway=" << opt.headway
                 << " k=" << opt.router.k << " reorder=" << opt.reorder << " improve=" << opt.improve);
    const auto errors = testutil::check_plan(bg.graph, inst, res.solution, ok);
    EXPECT_TRUE(errors.empty()) << errors.front();
    if (ok) {
      EXPECT_TRUE(res.metrics.validated);
    } else {  // a clean failure: it says why, naming robots
      EXPECT_TRUE(res.status == PlanStatus::kNoProgress || res.status == PlanStatus::kStepLimit)
          << to_string(res.status);
      EXPECT_NE(res.message.find("robot"), std::string::npos) << res.message;
      std::cerr << "unsolved (known stay weakness): " << res.message.substr(0, 200) << '\n';
    }
  }
  EXPECT_GT(runs, 20);
  // Measured: 38 of 40 runs solve; the two left are stay livelocks in tiny two-way corridors.
  EXPECT_GE(solved * 10, runs * 9) << solved << " of " << runs << " solved";
  RecordProperty("solved", solved);
}

}  // namespace
}  // namespace tracs
