// The planner on layouts other than warehouses (scripts/make-layout-maps; the README's *Layouts
// other than warehouses*): open floor, scattered obstacles, rooms behind doors, mazes with
// two-cell corridors and with one-cell corridors and loops, and a tree maze of one-cell two-way
// corridors. Both variants, every plan through the validator and the graph's allowed moves.
#include <gtest/gtest.h>

#include <string>

#include "planner_test_util.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/planner.hpp"

namespace tracs {
namespace {

struct Layout {
  const char* map;
  double stay_share;    // robots per free cell under `stay`
  double vanish_share;  // ... and under `vanish`
};

class Layouts : public ::testing::TestWithParam<Layout> {};

TEST_P(Layouts, BothVariantsSolvedAndValid) {
  const Layout& l = GetParam();
  const Grid grid = read_map(std::string(TRACS_TEST_DATA) + "/layouts/" + l.map + ".map");
  const BuiltGraph bg = build_routing_graph(grid);
  for (const Variant v : {Variant::kStay, Variant::kVanish}) {
    const double share = v == Variant::kStay ? l.stay_share : l.vanish_share;
    const auto n = static_cast<std::size_t>(share * static_cast<double>(grid.free_count()));
    const Instance inst = random_instance(grid, n, 1);
    PlanOptions opt;
    opt.variant = v;
    opt.time_limit_s = 120;
    const PlanResult res = solve(bg, inst, opt);
    ASSERT_EQ(res.status, PlanStatus::kSolved)
        << l.map << " " << to_string(v) << " N=" << n << ": " << res.message;
    EXPECT_TRUE(res.metrics.validated);
    testutil::expect_valid_plan(bg.graph, inst, res.solution);
  }
}

// `stay` at 10% of the free cells and `vanish` at 40% (as on the presets); the tree maze and the
// one-cell maze with loops at 5% under `stay` (at 10% the planner leaves them, Known limits).
INSTANTIATE_TEST_SUITE_P(Maps, Layouts,
                         ::testing::Values(Layout{"empty-32-32", 0.1, 0.4},
                                           Layout{"random-32-32-20", 0.1, 0.4},
                                           Layout{"room-31-31-7", 0.1, 0.4}, Layout{"maze-31-31-2", 0.1, 0.4},
                                           Layout{"maze-33-33-1-loops", 0.05, 0.4},
                                           Layout{"maze-17-17-1", 0.05, 0.2}),
                         [](const auto& info) {
                           std::string s = info.param.map;
                           for (char& c : s) c = c == '-' ? '_' : c;
                           return s;
                         });

}  // namespace
}  // namespace tracs
