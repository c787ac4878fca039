// build_routing_graph on seeded random maps: whatever the layout, every free region ends up
// strongly connected, bridges are two-way, and the repair is what gets it there.
#include <gtest/gtest.h>

#include "graph_test_maps.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

Grid random_grid(Rng& rng, int w, int h, double blocked) {
  std::vector<std::uint8_t> free(static_cast<std::size_t>(w * h));
  for (auto& f : free) f = rng.uniform() >= blocked ? 1 : 0;
  return Grid(w, h, std::move(free));
}

TEST(GraphBuilderRandom, EveryRegionStronglyConnectedAfterRepair) {
  Rng rng(20260314);
  int repaired_maps = 0;
  int broken_without_repair = 0;
  for (int i = 0; i < 60; ++i) {
    const int w = 6 + static_cast<int>(rng.below(11));
    const int h = 6 + static_cast<int>(rng.below(11));
    const Grid g = random_grid(rng, w, h, 0.1 + 0.3 * rng.uniform());
    const BuiltGraph b = build_routing_graph(g);
    ASSERT_TRUE(b.report.strongly_connected) << "map " << i;
    ASSERT_EQ(b.report.components, b.report.free_components) << "map " << i;
    ASSERT_EQ(testing::unreachable_pairs(b.graph), 0) << "map " << i;
    // Bridges are allowed both ways.
    const std::vector<std::uint8_t> bridges = bridge_moves(g);
    for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
      ASSERT_EQ(b.graph.moves(c) & bridges[c], bridges[c]) << "map " << i << " cell " << c;
    }
    // The report counts every free cell once.
    EXPECT_EQ(b.report.one_way_cells + b.report.two_way_cells + b.report.isolated_cells,
              static_cast<int>(g.free_count()));
    repaired_maps += !b.report.repaired_cells.empty();
    GraphOptions no_repair;
    no_repair.repair = false;
    const BuiltGraph raw = build_routing_graph(g, no_repair);
    broken_without_repair += !raw.report.strongly_connected;
    EXPECT_TRUE(raw.report.repaired_cells.empty());
    if (raw.report.strongly_connected) {
      EXPECT_TRUE(b.report.repaired_cells.empty()) << "map " << i;
    }
  }
  // The sample exercises the repair, not only the initial orientation.
  EXPECT_GT(broken_without_repair, 0);
  EXPECT_EQ(repaired_maps, broken_without_repair);
}

TEST(GraphBuilderRandom, RepairWithoutLaneReversalsStillConnects) {
  Rng rng(7);
  GraphOptions two_way_only;
  two_way_only.max_flip_trials = 0;
  for (int i = 0; i < 30; ++i) {
    const Grid g = random_grid(rng, 12, 12, 0.25);
    const BuiltGraph b = build_routing_graph(g, two_way_only);
    ASSERT_TRUE(b.report.strongly_connected) << "map " << i;
    EXPECT_EQ(b.report.flipped_lanes, 0);
    ASSERT_EQ(testing::unreachable_pairs(b.graph), 0) << "map " << i;
  }
}

}  // namespace
}  // namespace tracs
