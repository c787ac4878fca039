// build_routing_graph: exact directions on tiny warehouses, reachability of every ordered pair,
// two-way dead ends and lone corridors, alternation of parallel aisles, multi-lane aisles.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "graph_test_maps.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs {
namespace {

using testing::grid_of;
using testing::mask_rows;
using testing::unreachable_pairs;

// Per column, the horizontal aisles crossing it top to bottom; counts neighbours that run the
// same way. An odd number of stacked lanes between the boundary lanes (which circle the map
// clockwise) forces exactly one such pair per column.
int same_direction_neighbours(const Grid& grid, const std::vector<Aisle>& aisles) {
  int worst = 0;
  for (int x = 0; x < grid.width(); ++x) {
    std::map<int, Move> by_row;
    for (const Aisle& a : aisles) {
      if (!a.horizontal) continue;
      for (Cell c : a.cells) {
        if (grid.point(c).x == x) by_row[grid.point(c).y] = a.direction;
      }
    }
    int same = 0;
    for (auto it = by_row.begin(); it != by_row.end() && std::next(it) != by_row.end(); ++it) {
      same += it->second == std::next(it)->second;
    }
    worst = std::max(worst, same);
  }
  return worst;
}

TEST(GraphBuilder, TinyWarehouseExactMask) {
  // clang-format off
  const Grid g = grid_of({".......",
                          ".@@.@@.",
                          ".......",
                          ".@@.@@.",
                          "......."});
  // clang-format on
  const BuiltGraph b = build_routing_graph(g);
  // Rows: top east, then counted from the bottom: bottom west, middle west. Columns: left
  // north, right south, middle south. The boundary circles clockwise.
  // clang-format off
  const std::vector<std::string> expected = {"1115114",
                                             "8004004",
                                             "8226226",
                                             "8004004",
                                             "8222222"};
  // clang-format on
  EXPECT_EQ(mask_rows(b.graph), expected);
  EXPECT_TRUE(b.report.strongly_connected);
  EXPECT_EQ(b.report.components, 1);
  EXPECT_EQ(b.report.two_way_cells, 0);
  EXPECT_TRUE(b.report.repaired_cells.empty());
  EXPECT_EQ(b.report.one_way_cells, static_cast<int>(g.free_count()));
  EXPECT_EQ(unreachable_pairs(b.graph), 0);
}

TEST(GraphBuilder, DeadEndStubAndLoneCorridorStayTwoWay) {
  // clang-format off
  const Grid g = grid_of({".....@@@@@.....",
                          ".....@@@@@.....",
                          "...............",
                          ".....@@@@@.....",
                          ".....@@@@@.....",
                          "@.@@@@@@@@@@@@@",
                          "@.@@@@@@@@@@@@@",
                          "@.@@@@@@@@@@@@@"});
  // clang-format on
  const BuiltGraph b = build_routing_graph(g);
  const RoutingGraph& rg = b.graph;
  for (int x = 5; x <= 9; ++x) EXPECT_TRUE(rg.is_two_way(g.cell({x, 2}))) << x;  // corridor
  for (int y = 5; y <= 7; ++y) EXPECT_TRUE(rg.is_two_way(g.cell({1, y}))) << y;  // stub
  EXPECT_NE(rg.segment_of(g.cell({5, 2})), rg.segment_of(g.cell({1, 5})));
  EXPECT_EQ(rg.segment_of(g.cell({5, 2})), rg.segment_of(g.cell({9, 2})));
  // Room cells, including the portals at the corridor ends, keep one-way links.
  for (Point p : {Point{0, 0}, Point{2, 2}, Point{4, 2}, Point{10, 2}, Point{1, 4}, Point{14, 4}}) {
    EXPECT_FALSE(rg.is_two_way(g.cell(p))) << p.x << "," << p.y;
  }
  EXPECT_EQ(b.report.two_way_cells, 8);
  EXPECT_EQ(b.report.bridge_links, 9);
  EXPECT_EQ(b.report.segments, 2);
  EXPECT_EQ(b.report.bare_two_way_links, 0);
  EXPECT_TRUE(b.report.strongly_connected);
  EXPECT_EQ(unreachable_pairs(rg), 0);
  // The corridor and the stub are the only aisles, both two-way.
  ASSERT_EQ(b.aisles.size(), 2U);
  for (const Aisle& a : b.aisles) EXPECT_TRUE(a.two_way);
}

TEST(GraphBuilder, ParallelAislesAlternate) {
  // clang-format off
  const Grid g = grid_of({"..........",
                          ".@@@@@@@@.",
                          "..........",
                          ".@@@@@@@@.",
                          "..........",
                          ".@@@@@@@@.",
                          ".........."});
  // clang-format on
  const BuiltGraph b = build_routing_graph(g);
  std::vector<Move> dirs;  // horizontal aisles top to bottom
  for (int y = 0; y < g.height(); y += 2) {
    const auto it = std::find_if(b.aisles.begin(), b.aisles.end(), [&](const Aisle& a) {
      return a.horizontal && g.point(a.cells.front()).y == y;
    });
    ASSERT_NE(it, b.aisles.end()) << "row " << y;
    EXPECT_FALSE(it->two_way);
    EXPECT_EQ(it->cells.size(), 8U);
    dirs.push_back(it->direction);
  }
  EXPECT_EQ(dirs, (std::vector<Move>{kEast, kWest, kEast, kWest}));
  EXPECT_EQ(same_direction_neighbours(g, b.aisles), 0);
  EXPECT_EQ(b.report.two_way_cells, 0);
  EXPECT_EQ(unreachable_pairs(b.graph), 0);
}

TEST(GraphBuilder, OddAisleCountHasOneSameDirectionPair) {
  // clang-format off
  const Grid g = grid_of({"..........",
                          ".@@@@@@@@.",
                          "..........",
                          ".@@@@@@@@.",
                          "..........",
                          ".@@@@@@@@.",
                          "..........",
                          ".@@@@@@@@.",
                          ".........."});
  // clang-format on
  const BuiltGraph b = build_routing_graph(g);
  EXPECT_EQ(same_direction_neighbours(g, b.aisles), 1);
  EXPECT_EQ(b.report.two_way_cells, 0);
  EXPECT_TRUE(b.report.strongly_connected);
  EXPECT_EQ(unreachable_pairs(b.graph), 0);
}

TEST(GraphBuilder, MultiLaneAisleLanesAreOneWayAndOpposite) {
  // clang-format off
  const Grid g = grid_of({"............",
                          ".@@@@@@@@@@.",
                          "............",
                          "............",
                          ".@@@@@@@@@@.",
                          "............"});
  // clang-format on
  const BuiltGraph b = build_routing_graph(g);
  const Aisle* lane[2] = {nullptr, nullptr};
  for (const Aisle& a : b.aisles) {
    if (a.horizontal && a.lanes == 2) lane[a.lane] = &a;
  }
  ASSERT_NE(lane[0], nullptr);
  ASSERT_NE(lane[1], nullptr);
  EXPECT_EQ(g.point(lane[0]->cells.front()).y, 2);
  EXPECT_EQ(g.point(lane[1]->cells.front()).y, 3);
  EXPECT_EQ(lane[0]->direction, opposite(lane[1]->direction));
  EXPECT_FALSE(lane[0]->two_way);
  EXPECT_FALSE(lane[1]->two_way);
  EXPECT_EQ(b.report.two_way_cells, 0);
  EXPECT_EQ(unreachable_pairs(b.graph), 0);
}

TEST(GraphBuilder, IrregularShelvesAndPillars) {
  const std::vector<std::vector<std::string>> maps = {
      {"..................", ".@@@@.@@@@@@.@@@..", "..................", "..@@@@@@.@@.@@@@@.",
       "..................", ".@@@.@@@@@@@@.@@..", ".................."},
      {"............", "..@.....@...", "............", ".....@......", "............", "..@.....@...",
       "............"},
      // A two-lane dead-end pocket off an open room: one-way with a U-turn, not two-way.
      // clang-format off
      {"....@@@@@@",
       "..........",
       "..........",
       "....@@@@@@"}};
  // clang-format on
  for (const auto& rows : maps) {
    const Grid g = grid_of(rows);
    const BuiltGraph b = build_routing_graph(g);
    EXPECT_TRUE(b.report.strongly_connected) << rows.front();
    EXPECT_EQ(unreachable_pairs(b.graph), 0) << rows.front();
    EXPECT_EQ(b.report.two_way_cells, 0) << rows.front();
  }
}

TEST(GraphBuilder, CornerRuleAvoidsTrapsAtInsideCorners) {
  // The pillar at (4,3) makes (3,3) an inside corner: its row lane ends there and its column
  // lane starts there. Alternation alone lets both enter (a trap); the corner rule does not.
  // clang-format off
  const Grid g = grid_of({"..........",
                          "..........",
                          ".@@@.@@@..",
                          "....@.....",
                          "..........",
                          ".........."});
  // clang-format on
  GraphOptions raw;
  raw.repair = false;
  raw.corner_rule = false;
  EXPECT_FALSE(build_routing_graph(g, raw).report.strongly_connected);
  raw.corner_rule = true;
  const BuiltGraph b = build_routing_graph(g, raw);
  EXPECT_TRUE(b.report.strongly_connected);
  const RoutingGraph& rg = b.graph;
  const Cell corner = g.cell({3, 3});
  EXPECT_TRUE(rg.allows(g.cell({2, 3}), corner) != rg.allows(g.cell({3, 4}), corner));
  EXPECT_EQ(unreachable_pairs(rg), 0);
}

TEST(GraphBuilder, RepairReversesCornerGroupsBeforeAddingTwoWay) {
  // A two-lane pocket (rows 5-6, x 4..9) entered only from the west on row 5 and left only to
  // the east on row 6 (or the reverse): both lanes must run the same way, against the
  // alternation.
  // clang-format off
  const Grid g = grid_of({"@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
                          "@..........................@",
                          "@..........................@",
                          "@...@@@@@@.@@@@@@.@@@@@@...@",
                          "@...@@@@@@.@@@@@@.@@@@@@...@",
                          "@.........@........@.......@",
                          "@..@.......................@",
                          "@...@@@@@@.@@@@@@.@@@@@@...@",
                          "@...@@@@@@.@@@@@@.@@@@@@...@",
                          "@..........................@",
                          "@..........................@",
                          "@@@@@@@@@@@@@@@@@@@@@@@@@@@@"});
  // clang-format on
  GraphOptions raw;
  raw.repair = false;
  const BuiltGraph before = build_routing_graph(g, raw);
  EXPECT_FALSE(before.report.strongly_connected);
  const BuiltGraph b = build_routing_graph(g);
  EXPECT_TRUE(b.report.strongly_connected);
  EXPECT_GT(b.report.flipped_lanes, 0);
  EXPECT_EQ(b.report.two_way_repairs, 0);
  EXPECT_EQ(b.report.two_way_cells, before.report.two_way_cells);
  EXPECT_FALSE(b.report.repaired_cells.empty());
  const std::uint8_t row5 = b.graph.moves(g.cell({6, 5})) & (kEast | kWest);
  const std::uint8_t row6 = b.graph.moves(g.cell({6, 6})) & (kEast | kWest);
  EXPECT_TRUE(row5 == kEast || row5 == kWest);
  EXPECT_EQ(row5, row6);
  EXPECT_EQ(unreachable_pairs(b.graph), 0);
}

TEST(GraphBuilder, DegenerateMaps) {
  {  // A lone corridor: every link is a bridge.
    const BuiltGraph b = build_routing_graph(grid_of({"......"}));
    EXPECT_EQ(mask_rows(b.graph), (std::vector<std::string>{"133332"}));
    EXPECT_EQ(b.report.two_way_cells, 6);
    EXPECT_EQ(b.report.segments, 1);
    EXPECT_TRUE(b.report.strongly_connected);
  }
  {  // Isolated cells and two regions: each region is its own strong component.
    const BuiltGraph b = build_routing_graph(grid_of({".@..", "@@@@", "..@."}));
    EXPECT_EQ(b.report.free_components, 4);
    EXPECT_EQ(b.report.components, 4);
    EXPECT_EQ(b.report.isolated_cells, 2);
    EXPECT_TRUE(b.report.strongly_connected);
  }
  {  // Two 2x2 rings joined by one link: a bridge between two cells that stay one-way.
    const BuiltGraph b = build_routing_graph(grid_of({"..@@", "....", "@@.."}));
    EXPECT_TRUE(b.report.strongly_connected);
    EXPECT_EQ(b.report.bridge_links, 1);
    EXPECT_EQ(b.report.two_way_cells, 0);
    EXPECT_EQ(b.report.bare_two_way_links, 1);
    EXPECT_EQ(unreachable_pairs(b.graph), 0);
  }
  {  // Nothing free.
    const BuiltGraph b = build_routing_graph(grid_of({"@@", "@@"}));
    EXPECT_EQ(b.report.components, 0);
    EXPECT_TRUE(b.report.strongly_connected);
  }
}

TEST(GraphBuilder, Deterministic) {
  const Grid g = read_map(TRACS_TEST_DATA "/warehouse-10-20-10-2-1.map");
  const BuiltGraph a = build_routing_graph(g);
  const BuiltGraph b = build_routing_graph(g);
  EXPECT_EQ(a.graph.move_mask(), b.graph.move_mask());
  EXPECT_EQ(a.aisles.size(), b.aisles.size());
}

TEST(GraphBuilder, MovingAiWarehousesStronglyConnectedWithOneWayAisles) {
  for (const char* name : {"warehouse-10-20-10-2-1.map", "warehouse-20-40-10-2-1.map"}) {
    const Grid g = read_map(std::string(TRACS_TEST_DATA) + "/" + name);
    const BuiltGraph b = build_routing_graph(g);
    EXPECT_TRUE(b.report.strongly_connected) << name;
    EXPECT_EQ(b.report.components, 1) << name;
    EXPECT_EQ(b.report.two_way_cells, 0) << name;
    EXPECT_EQ(b.report.bare_two_way_links, 0) << name;
    EXPECT_GT(b.report.aisles, 0) << name;
    for (const Aisle& a : b.aisles) EXPECT_FALSE(a.two_way) << name;
    EXPECT_LE(same_direction_neighbours(g, b.aisles), 1) << name;
    // The routing graph holds exactly the builder's mask, and every cell can leave.
    for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
      if (g.is_free(c)) {
        ASSERT_NE(b.graph.moves(c), 0) << name;
      }
    }
    EXPECT_EQ(b.report.junctions, static_cast<int>(b.graph.junctions().size()));
  }
}

TEST(GraphBuilder, GeneratedPresetsStronglyConnectedWithOneWayAisles) {
  for (const char* preset : {"81x125", "207x457"}) {
    const Grid g = generate_warehouse(warehouse_preset(preset));
    const BuiltGraph b = build_routing_graph(g);
    EXPECT_TRUE(b.report.strongly_connected) << preset;
    EXPECT_EQ(b.report.two_way_cells, 0) << preset;
    EXPECT_GT(b.report.aisles, 0) << preset;
    for (const Aisle& a : b.aisles) EXPECT_FALSE(a.two_way) << preset;
    EXPECT_LE(same_direction_neighbours(g, b.aisles), 1) << preset;
  }
}

}  // namespace
}  // namespace tracs
