#include "tracs/rough_layout.hpp"

#include <algorithm>
#include <vector>

#include "tracs/rng.hpp"

namespace tracs {
namespace {

// Blocked 4-connected groups of cells that do not touch the map's edge (the shelf blocks);
// label -1 for free cells and the wall ring.
std::vector<std::int32_t> shelf_blocks(const Grid& g, std::int32_t& count) {
  std::vector<std::int32_t> label(g.size(), -2);  // -2: not visited
  count = 0;
  std::vector<Cell> stack, group;
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    if (g.is_free(c)) label[c] = -1;
    if (label[c] != -2) continue;
    group.clear();
    stack.assign(1, c);
    label[c] = count;
    bool edge = false;
    while (!stack.empty()) {
      const Cell v = stack.back();
      stack.pop_back();
      group.push_back(v);
      const Point p = g.point(v);
      edge |= p.x == 0 || p.y == 0 || p.x == g.width() - 1 || p.y == g.height() - 1;
      for (Move m : kMoves) {
        const Cell d = g.step(v, m);
        if (d == kNoCell || g.is_free(d) || label[d] != -2) continue;
        label[d] = count;
        stack.push_back(d);
      }
    }
    if (edge) {
      for (const Cell v : group) label[v] = -1;
    } else {
      ++count;
    }
  }
  return label;
}

}  // namespace

Grid roughen(const Grid& grid, std::uint64_t seed, const RoughLayout& rough) {
  if (grid.size() == 0) return grid;  // nothing to draw cells from
  Rng rng(seed ^ 0x2b1c0ffee5ULL);
  std::int32_t blocks = 0;
  const std::vector<std::int32_t> label = shelf_blocks(grid, blocks);
  std::vector<std::uint8_t> removed(static_cast<std::size_t>(blocks), 0);
  for (auto& r : removed) r = rng.uniform() < rough.remove_block ? 1 : 0;
  std::vector<std::uint8_t> free(grid.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    free[c] = grid.is_free(c) || (label[c] >= 0 && removed[static_cast<std::size_t>(label[c])]) ? 1 : 0;
  }
  const auto inner = [&](Point p) {
    return p.x > 0 && p.y > 0 && p.x < grid.width() - 1 && p.y < grid.height() - 1;
  };
  // Out-of-range settings are clamped: no rectangles, sides of one cell, no pillars.
  const auto side = static_cast<std::uint64_t>(std::max(1, rough.rectangle_side_max));
  const int rects =
      static_cast<int>(rng.below(static_cast<std::uint64_t>(std::max(0, rough.rectangles_max)) + 1));
  for (int r = 0; r < rects; ++r) {
    const int w = 1 + static_cast<int>(rng.below(side));
    const int h = 1 + static_cast<int>(rng.below(side));
    const int x0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.width())));
    const int y0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.height())));
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) {
        if (inner(Point{x, y})) free[grid.cell(Point{x, y})] = 0;
      }
    }
  }
  std::vector<Cell> open;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (free[c]) open.push_back(c);
  }
  const auto pillars = static_cast<std::size_t>(rng.uniform() * std::clamp(rough.pillar_share_max, 0.0, 1.0) *
                                                static_cast<double>(open.size()));
  for (std::size_t k = 0; k < pillars && !open.empty(); ++k) free[open[rng.below(open.size())]] = 0;
  return Grid(grid.width(), grid.height(), std::move(free));
}

}  // namespace tracs
