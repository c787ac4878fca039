// RoutingGraph::from_moves: junctions, edges and two-way segments derived from a move mask.
#include <gtest/gtest.h>

#include <sstream>

#include "test_maps.hpp"
#include "tracs/map_io.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs {
namespace {

// The ring of test_maps.hpp: the stub makes (2,0) a junction and (3,0..2) one two-way segment.
TEST(RoutingGraphDerive, RingWithStub) {
  const RoutingGraph rg = testing::ring_with_stub();
  const Grid& g = rg.grid();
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
