#include <gtest/gtest.h>

#include <sstream>

#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"

namespace tracs {
namespace {

Grid grid_from(const std::string& text) {
  std::istringstream in(text);
  return parse_map(in, "test.map");
}

TEST(Grid, CoordinatesAreColumnRow) {
  const Grid g = grid_from("type octile\nheight 2\nwidth 3\nmap\n..@\nT.G\n");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.free_count(), 4u);
  EXPECT_TRUE(g.is_free(Point{0, 0}));
  EXPECT_FALSE(g.is_free(Point{2, 0}));
  EXPECT_FALSE(g.is_free(Point{0, 1}));
  EXPECT_TRUE(g.is_free(Point{2, 1}));
  EXPECT_EQ(g.cell(Point{2, 1}), 5);
  EXPECT_EQ(g.point(5), (Point{2, 1}));
  EXPECT_EQ(g.step(0, kEast), 1);
  EXPECT_EQ(g.step(1, kEast), kNoCell);   // blocked
  EXPECT_EQ(g.step(0, kNorth), kNoCell);  // outside
  EXPECT_EQ(g.move_between(1, 4), kSouth);
  const std::vector<std::uint8_t>& mask = g.free_mask();
  ASSERT_EQ(mask.size(), g.size());
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) EXPECT_EQ(mask[c] != 0, g.is_free(c)) << c;
}

TEST(Grid, BfsAndComponents) {
  const Grid g = grid_from("type octile\nheight 3\nwidth 4\nmap\n..@.\n@.@.\n...@\n");
  const auto d = bfs_distances(g, g.cell({0, 0}));
  EXPECT_EQ(d[g.cell({2, 2})], 4);
  EXPECT_EQ(d[g.cell({3, 0})], kUnreachable);
  const Components c = connected_components(g);
  EXPECT_EQ(c.size.size(), 2u);
  EXPECT_EQ(c.size[c.largest()], 6);
}

}  // namespace
}  // namespace tracs
