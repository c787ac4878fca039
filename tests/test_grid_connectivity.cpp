// bridge_moves and strong_components on small grids with known answers.
#include <gtest/gtest.h>

#include "graph_test_maps.hpp"
#include "tracs/grid_connectivity.hpp"

namespace tracs {
namespace {

using testing::grid_of;

TEST(GridConnectivity, BridgesOfRingWithTail) {
  // A 3x3 ring around a pillar, with a two-cell tail off its right side.
  // clang-format off
  const Grid g = grid_of({"...@@",
                          ".@...",
                          "...@@"});
  // clang-format on
  const std::vector<std::uint8_t> b = bridge_moves(g);
  EXPECT_EQ(b[g.cell({2, 1})], kEast);
  EXPECT_EQ(b[g.cell({3, 1})], kEast | kWest);
  EXPECT_EQ(b[g.cell({4, 1})], kWest);
  for (Point p : {Point{0, 0}, Point{1, 0}, Point{2, 0}, Point{0, 1}, Point{0, 2}, Point{2, 2}}) {
    EXPECT_EQ(b[g.cell(p)], 0) << p.x << "," << p.y;
  }
}

TEST(GridConnectivity, StrongComponentsOfAChainAndACycle) {
  const Grid g = grid_of({"...", "...", "@@@"});
  std::vector<std::uint8_t> m(g.size(), 0);
  // Row 0 a one-way chain east; row 1 a two-cell cycle plus a cell only entered.
  m[g.cell({0, 0})] = kEast;
  m[g.cell({1, 0})] = kEast;
  m[g.cell({0, 1})] = kEast;
  m[g.cell({1, 1})] = kWest | kEast;
  const StrongComponents s = strong_components(g, m);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.label[g.cell({0, 1})], s.label[g.cell({1, 1})]);
  EXPECT_NE(s.label[g.cell({0, 0})], s.label[g.cell({1, 0})]);
  EXPECT_EQ(s.label[g.cell({0, 2})], -1);
  // Sinks come first: (2,0) is reached from (1,0), which is reached from (0,0).
  EXPECT_LT(s.label[g.cell({2, 0})], s.label[g.cell({1, 0})]);
  EXPECT_LT(s.label[g.cell({1, 0})], s.label[g.cell({0, 0})]);
  EXPECT_LT(s.label[g.cell({2, 1})], s.label[g.cell({1, 1})]);
}

TEST(GridConnectivity, MovesBetweenDropsEveryMoveOutOfOrIntoACellNotFree) {
  const Grid g = grid_of({"....", "...."});
  const std::vector<std::uint8_t> all(g.size(), kEast | kWest | kSouth | kNorth);
  std::vector<std::uint8_t> free(g.size(), 1);
  free[g.cell({1, 0})] = 0;
  const std::vector<std::uint8_t> m = moves_between(g, all, free);
  EXPECT_EQ(m[g.cell({1, 0})], 0);       // out of it
  EXPECT_EQ(m[g.cell({0, 0})], kSouth);  // into it (east), off the map (west, north)
  EXPECT_EQ(m[g.cell({2, 0})], kEast | kSouth);
  EXPECT_EQ(m[g.cell({1, 1})], kEast | kWest);
  EXPECT_EQ(m[g.cell({3, 1})], kWest | kNorth);  // elsewhere only the map's edge
}

TEST(GridConnectivity, DeepSearchesDoNotRecurse) {
  // A 1 x 200000 corridor: a recursive DFS would overflow the stack here.
  const int n = 200000;
  const Grid g(n, 1, std::vector<std::uint8_t>(n, 1));
  const std::vector<std::uint8_t> b = bridge_moves(g);
  EXPECT_EQ(b[0], kEast);
  EXPECT_EQ(b[n / 2], kEast | kWest);
  std::vector<std::uint8_t> m(g.size(), kEast | kWest);
  m[0] = kEast;
  m[n - 1] = kWest;
  EXPECT_EQ(strong_components(g, m).count, 1);
}

}  // namespace
}  // namespace tracs
