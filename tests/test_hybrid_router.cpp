// HybridRouter (paper Algorithm 1): exact routes on hand-made graphs, shortest routes over
// the allowed moves on small warehouses (both the prepared table and the A* + cache path),
// validity of every route, thread-count independence, and the cache.
#include <gtest/gtest.h>

#include <deque>
#include <sstream>

#include "test_maps.hpp"
#include "toy_orientation.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/graph_route_cache.hpp"
#include "tracs/hybrid_router.hpp"
#include "tracs/junction_table.hpp"
#include "tracs/map_io.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

// Shortest distances over allowed moves (the optimum the router must match).
std::vector<int> directed_bfs(const RoutingGraph& g, Cell s) {
  std::vector<int> d(g.grid().size(), -1);
  std::deque<Cell> q{s};
  d[s] = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    for (Move m : kMoves) {
      const Cell n = g.grid().step(c, m);
      if (n != kNoCell && d[n] < 0 && g.allows(c, n)) {
        d[n] = d[c] + 1;
        q.push_back(n);
      }
    }
  }
  return d;
}

void expect_valid(const RoutingGraph& g, const std::vector<Cell>& r, Cell s, Cell t) {
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front(), s);
  EXPECT_EQ(r.back(), t);
  for (std::size_t i = 1; i < r.size(); ++i) {
    ASSERT_TRUE(g.allows(r[i - 1], r[i])) << "step " << i << " of a route " << s << "->" << t;
  }
}

std::vector<Cell> cells(const Grid& g, std::initializer_list<Point> ps) {
  std::vector<Cell> out;
  for (Point p : ps) out.push_back(g.cell(p));
  return out;
}

// Shelf blocks with one-lane aisles and cross aisles, oriented by the toy policy.
Grid small_warehouse() {
  return testing::grid_of_lines(
      "......................\n"
      "..@@@@.@@@@.@@@@.@@@..\n"
      "..@@@@.@@@@.@@@@.@@@..\n"
      "......................\n"
      "..@@@@.@@@@.@@@@.@@@..\n"
      "..@@@@.@@@@.@@@@.@@@..\n"
      "......................\n"
      "..@@@@.@@@@.@@@@.@@@..\n"
      "......................\n");
}

TEST(HybridRouter, ExactRouteAroundRing) {
  const RoutingGraph rg = testing::ring_with_stub();
  const Grid& g = rg.grid();
  for (bool table : {true, false}) {
    HybridRouter router(rg, {.k = 4, .radius = 12, .threads = 1, .use_table = table});
    EXPECT_EQ(router.has_table(), table);
    // Against the ring's direction the only way is all the way round.
    EXPECT_EQ(router.route(g.cell({1, 0}), g.cell({0, 0})),
              cells(g, {{1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {0, 0}}));
    // From the stub's dead end: up the two-way stub, onto the ring, round to (1,0).
    EXPECT_EQ(
        router.route(g.cell({3, 2}), g.cell({1, 0})),
        cells(g, {{3, 2}, {3, 1}, {3, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {0, 0}, {1, 0}}));
    // Direct along the ring, no junction on the way.
    EXPECT_EQ(router.route(g.cell({2, 1}), g.cell({0, 2})), cells(g, {{2, 1}, {2, 2}, {1, 2}, {0, 2}}));
    EXPECT_EQ(router.route(g.cell({1, 2}), g.cell({1, 2})), cells(g, {{1, 2}}));
  }
}

TEST(HybridRouter, UnreachableAndBlockedGiveEmpty) {
  const Grid g = testing::grid_of_lines("....\n@@@@\n....\n");
  std::vector<std::uint8_t> m(g.size(), 0);
  for (int x = 0; x < 3; ++x) m[g.cell({x, 0})] = kEast;  // a one-way lane, no way back
  for (int x = 0; x < 4; ++x) m[g.cell({x, 2})] = kEast | kWest;
  const RoutingGraph rg = RoutingGraph::from_moves(g, m);
  for (bool table : {true, false}) {
    HybridRouter router(rg, {.use_table = table});
    EXPECT_TRUE(router.route(g.cell({3, 0}), g.cell({0, 0})).empty());
    EXPECT_TRUE(router.route(g.cell({0, 0}), g.cell({0, 2})).empty());  // other region
    EXPECT_TRUE(router.route(g.cell({0, 1}), g.cell({0, 0})).empty());  // blocked start
    EXPECT_EQ(router.route(g.cell({0, 0}), g.cell({3, 0})).size(), 4u);
    EXPECT_EQ(router.route(g.cell({3, 2}), g.cell({0, 2})).size(), 4u);  // two-way lane
  }
}

// Every ordered pair of free cells: the route is valid and as short as the allowed moves
// permit, whether the graph legs come from the table or from A* with the cache. `min_pairs`
// guards against a policy that connects (almost) nothing.
void expect_shortest_everywhere(const RoutingGraph& rg, int min_pairs) {
  const Grid& g = rg.grid();
  HybridRouter with_table(rg, {.use_table = true});
  HybridRouter with_astar(rg, {.use_table = false});
  ASSERT_TRUE(with_table.has_table());
  int reachable = 0;
  for (Cell s = 0; s < static_cast<Cell>(g.size()); ++s) {
    if (!g.is_free(s)) continue;
    const std::vector<int> d = directed_bfs(rg, s);
    for (Cell t = 0; t < static_cast<Cell>(g.size()); ++t) {
      if (!g.is_free(t)) continue;
      for (HybridRouter* r : {&with_table, &with_astar}) {
        const std::vector<Cell> route = r->route(s, t);
        if (d[t] < 0) {
          EXPECT_TRUE(route.empty());
          continue;
        }
        expect_valid(rg, route, s, t);
        ASSERT_EQ(static_cast<int>(route.size()) - 1, d[t]) << s << "->" << t;
      }
      reachable += d[t] >= 0;
    }
  }
  EXPECT_GE(reachable, min_pairs);
  EXPECT_GT(with_astar.stats().cache_hits, 0u);
  EXPECT_GT(with_table.stats().table_lookups, 0u);
}

TEST(HybridRouter, ShortestOverAllowedMovesOnSmallWarehouse) {
  const Grid g = small_warehouse();
  expect_shortest_everywhere(test::toy_oriented_graph(g), 10000);
  const std::size_t n = g.free_count();
  expect_shortest_everywhere(build_routing_graph(g).graph, static_cast<int>(n * n));
}

// Dead-end stubs, a lone corridor and a pillar: the builder keeps some links two-way, so the
// local searches meet lanes that lead both ways.
TEST(HybridRouter, ShortestOverAllowedMovesWithTwoWayLanes) {
  const Grid g = testing::grid_of_lines(
      "..........@...\n"
      ".@@@@.@@.@@.@.\n"
      ".......@......\n"
      "@@@.@@@@@@@.@@\n"
      "..........@...\n"
      ".@@.@@.@......\n"
      "...........@..\n");
  const BuiltGraph built = build_routing_graph(g);
  ASSERT_TRUE(built.report.strongly_connected);
  ASSERT_GT(built.report.two_way_cells, 0);
  const std::size_t n = g.free_count();
  expect_shortest_everywhere(built.graph, static_cast<int>(n * n));
}

TEST(HybridRouter, TableMatchesGraphAStar) {
  const RoutingGraph rg = test::toy_oriented_graph(small_warehouse());
  const auto table = JunctionTable::build(rg, 1 << 20, 2);
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(JunctionTable::build(rg, 100, 1), nullptr);  // over the memory cap
  GraphSearchScratch scratch;
  std::uint64_t expansions = 0;
  const auto& js = rg.junctions();
  for (std::size_t a = 0; a < js.size(); ++a) {
    for (std::size_t b = 0; b < js.size(); ++b) {
      const GraphRoute r = graph_astar(rg, js[a], js[b], scratch, expansions);
      ASSERT_EQ(table->distance(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b)), r.cost);
    }
  }
}

TEST(HybridRouter, CacheReturnsWhatAFreshSearchReturns) {
  const RoutingGraph rg = test::toy_oriented_graph(small_warehouse());
  GraphRouteCache cache(rg);
  GraphSearchScratch scratch;
  GraphSearchScratch fresh_scratch;
  std::uint64_t expansions = 0;
  const auto& js = rg.junctions();
  for (int round = 0; round < 2; ++round) {
    Rng pick(11);  // the same pairs in both rounds: misses first, hits second
    for (int i = 0; i < 300; ++i) {
      const Cell a = js[pick.below(js.size())];
      const Cell b = js[pick.below(js.size())];
      bool hit = false;
      const GraphRoute cached = cache.get(a, b, scratch, expansions, hit);
      const GraphRoute fresh = graph_astar(rg, a, b, fresh_scratch, expansions);
      EXPECT_EQ(cached.cost, fresh.cost);
      EXPECT_EQ(cached.edges, fresh.edges);
      if (round == 1) {
        EXPECT_TRUE(hit);
      }
    }
  }
  EXPECT_GT(cache.size(), 0u);
}

// 1 and 4 threads give the same routes on the MovingAI warehouse, with the table (route_all
// on 4 threads against route() one robot at a time: one table build keeps this cheap under
// TSan) and with A* and caches filled in different orders.
TEST(HybridRouter, ParallelRoutesIndependentOfThreadCount) {
  const Grid g = read_map(TRACS_TEST_DATA "/warehouse-10-20-10-2-1.map");
  const RoutingGraph rg = build_routing_graph(g).graph;
  std::vector<Cell> free;
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    if (g.is_free(c)) free.push_back(c);
  }
  Rng rng(3);
  std::vector<Cell> starts, goals;
  for (int i = 0; i < 400; ++i) {
    starts.push_back(free[rng.below(free.size())]);
    goals.push_back(free[rng.below(free.size())]);
  }
  HybridRouter table(rg, {.threads = 4, .use_table = true});
  ASSERT_TRUE(table.has_table());
  const auto a = table.route_all(starts, goals);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(table.route(starts[i], goals[i]), a[i]);
    expect_valid(rg, a[i], starts[i], goals[i]);  // one strongly connected region: all routed
  }
  HybridRouter one(rg, {.threads = 1, .use_table = false});
  HybridRouter four(rg, {.threads = 4, .use_table = false});
  const auto b = one.route_all(starts, goals);
  ASSERT_EQ(four.route_all(starts, goals), b);
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].size(), a[i].size());  // both shortest; ties may differ between the two
  }
  for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(four.route(starts[i], goals[i]), b[i]);
  EXPECT_GT(four.stats().cache_hits, 0u);
}

TEST(HybridRouter, RejectsBadOptions) {
  const RoutingGraph rg = testing::ring_with_stub();
  EXPECT_THROW(HybridRouter(rg, {.k = 0}), std::invalid_argument);
  EXPECT_THROW(HybridRouter(rg, {.threads = 0}), std::invalid_argument);
  HybridRouter r(rg, {});
  EXPECT_THROW(r.route_all({0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tracs
