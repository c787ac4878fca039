// RoutingGraph::from_moves: junctions, edges and two-way segments derived from a move mask.
#include <gtest/gtest.h>

#include <sstream>

#include "test_maps.hpp"
#include "tracs/map_io.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs {
namespace {

// A 4x3 ring around one pillar, driven clockwise, with a two-way stub off its top-right.
TEST(RoutingGraphDerive, RingWithStub) {
  const Grid g = testing::grid_of_lines("....\n.@..\n....\n");
  std::vector<std::uint8_t> m(g.size(), 0);
  auto at = [&](int x, int y) -> std::uint8_t& { return m[g.cell({x, y})]; };
  // Ring cells (x in 0..2, y in 0..2 except pillar (1,1)): clockwise.
  at(0, 0) = kEast;
  at(1, 0) = kEast;
  at(2, 0) = kSouth | kEast;
  at(2, 1) = kSouth;
  at(2, 2) = kWest;
  at(1, 2) = kWest;
  at(0, 2) = kNorth;
  at(0, 1) = kNorth;
  at(3, 0) = kWest | kSouth;
  at(3, 1) = kNorth | kSouth;
  at(3, 2) = kNorth;  // stub column x=3
  const RoutingGraph rg = RoutingGraph::from_moves(g, m);
  EXPECT_TRUE(rg.allows(g.cell({0, 0}), g.cell({1, 0})));
  EXPECT_FALSE(rg.allows(g.cell({1, 0}), g.cell({0, 0})));
  EXPECT_TRUE(rg.is_junction(g.cell({2, 0})));  // the ring meets the stub here
  EXPECT_FALSE(rg.is_junction(g.cell({1, 0})));
  EXPECT_TRUE(rg.is_junction(g.cell({3, 2})));  // dead end
  // The stub is two-way from (3,0) to (3,2); (2,0) keeps one-way ring links, so it is a portal.
  EXPECT_TRUE(rg.is_two_way(g.cell({3, 1})));
  EXPECT_EQ(rg.segment_of(g.cell({3, 0})), rg.segment_of(g.cell({3, 2})));
  EXPECT_FALSE(rg.is_two_way(g.cell({2, 0})));
  EXPECT_EQ(rg.segment_count(), 1);
  // The ring is one edge from (2,0) back to itself through the other 7 cells.
  const std::int32_t ring = rg.edge_from(g.cell({2, 0}), g.cell({2, 1}));
  ASSERT_GE(ring, 0);
  EXPECT_EQ(rg.edges()[ring].to, g.cell({2, 0}));
  EXPECT_EQ(rg.edges()[ring].length(), 8);
  EXPECT_FALSE(rg.edges()[ring].two_way);
  const std::int32_t stub = rg.edge_from(g.cell({2, 0}), g.cell({3, 0}));
  ASSERT_GE(stub, 0);
  EXPECT_TRUE(rg.edges()[stub].two_way);
  EXPECT_EQ(rg.edges()[stub].to, g.cell({3, 2}));
  EXPECT_EQ(rg.edge_of(g.cell({1, 2})), ring);
}

}  // namespace
}  // namespace tracs
