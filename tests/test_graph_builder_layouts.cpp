// build_routing_graph on seeded warehouse-like layouts it was not tuned on: shelf blocks of
// random size, one- to three-lane aisles and cross aisles, missing and shortened shelves,
// pillars, dead-end pockets in the walls, side open areas, both orientations.
#include <gtest/gtest.h>

#include "graph_test_maps.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

Grid random_warehouse(Rng& r) {
  const int bw = 3 + static_cast<int>(r.below(10));  // shelf block
  const int bh = 1 + static_cast<int>(r.below(4));
  const int aisle = 1 + static_cast<int>(r.below(3));
  const int cross = 1 + static_cast<int>(r.below(3));
  const int nx = 2 + static_cast<int>(r.below(6));
  const int ny = 2 + static_cast<int>(r.below(6));
  const int side = static_cast<int>(r.below(8));
  const int top = static_cast<int>(r.below(4));
  const bool transpose = r.below(2) == 1;
  int w = 2 + 2 * side + nx * bw + (nx - 1) * cross + (r.below(2) == 1 ? 2 * cross : 0);
  int h = 2 + 2 * top + ny * bh + (ny + 1) * aisle;
  std::vector<std::uint8_t> f(static_cast<std::size_t>(w * h), 1);
  auto block = [&](int x, int y) { f[static_cast<std::size_t>(y * w + x)] = 0; };
  for (int x = 0; x < w; ++x) block(x, 0), block(x, h - 1);
  for (int y = 0; y < h; ++y) block(0, y), block(w - 1, y);
  const int x0 = 1 + side + (w - 2 - 2 * side - (nx * bw + (nx - 1) * cross)) / 2;
  const int y0 = 1 + top + aisle;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      if (r.uniform() < 0.1) continue;
      const int len = bw - (r.uniform() < 0.2 ? static_cast<int>(r.below(bw)) : 0);
      for (int dx = 0; dx < len; ++dx) {
        for (int dy = 0; dy < bh; ++dy) block(x0 + i * (bw + cross) + dx, y0 + j * (bh + aisle) + dy);
      }
    }
  }
  const int pillars = static_cast<int>(r.below(6));
  for (int k = 0; k < pillars; ++k) {
    block(1 + static_cast<int>(r.below(w - 2)), 1 + static_cast<int>(r.below(h - 2)));
  }
  const int pockets = static_cast<int>(r.below(4));
  for (int k = 0; k < pockets; ++k) f[static_cast<std::size_t>(1 + r.below(w - 2))] = 1;
  if (transpose) {
    std::vector<std::uint8_t> t(f.size());
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x)
        t[static_cast<std::size_t>(x * h + y)] = f[static_cast<std::size_t>(y * w + x)];
    }
    std::swap(w, h);
    f = std::move(t);
  }
  return Grid(w, h, std::move(f));
}

TEST(GraphBuilderLayouts, StronglyConnectedWithoutExtraTwoWayCells) {
  Rng rng(42);
  int repaired = 0;
  for (int i = 0; i < 150; ++i) {
    const Grid g = random_warehouse(rng);
    const BuiltGraph b = build_routing_graph(g);
    ASSERT_TRUE(b.report.strongly_connected) << "layout " << i;
    ASSERT_TRUE(testing::strongly_connected_by_bfs(b.graph)) << "layout " << i;
    // Only bridges (wall pockets, stubs) are two-way: the repair never needed more.
    GraphOptions raw;
    raw.repair = false;
    EXPECT_EQ(b.report.two_way_cells, build_routing_graph(g, raw).report.two_way_cells) << "layout " << i;
    EXPECT_EQ(b.report.two_way_repairs, 0) << "layout " << i;
    repaired += !b.report.repaired_cells.empty();
  }
  EXPECT_LT(repaired, 15);  // the initial orientation is almost always right already
}

}  // namespace
}  // namespace tracs
