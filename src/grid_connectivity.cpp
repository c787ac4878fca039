#include "tracs/grid_connectivity.hpp"

#include <algorithm>

namespace tracs {

namespace {

// A DFS frame. `low` lives here, not in a per-cell array: it is only read while its cell is on
// the DFS path (finished cells are consulted through their discovery index), and keeping it in
// the frame saves 4 bytes per cell of memory traffic on 10^6-cell maps.
struct Frame {
  Cell cell;
  std::int32_t low;
  std::uint8_t next;  // index into kMoves of the next neighbour to try
  std::uint8_t from;  // move that led here from the parent (0 for roots)
};

}  // namespace

std::vector<std::uint8_t> bridge_moves(const Grid& grid, std::int32_t* regions) {
  // Tarjan's bridge search: a tree link (p, v) is a bridge when no back link from v's subtree
  // reaches p or above (low(v) > tin[p]). The grid has no parallel links, so skipping the
  // parent link by direction is exact.
  const auto n = static_cast<Cell>(grid.size());
  std::vector<std::uint8_t> bridges(grid.size(), 0);
  std::vector<std::int32_t> tin(grid.size(), -1);
  std::vector<Frame> stack;
  stack.reserve(grid.free_count());
  std::int32_t timer = 0;
  std::int32_t roots = 0;
  for (Cell root = 0; root < n; ++root) {
    if (!grid.is_free(root) || tin[root] >= 0) continue;
    ++roots;
    tin[root] = timer++;
    stack.push_back({root, tin[root], 0, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < kMoves.size()) {
        const Move m = kMoves[f.next++];
        if (f.from != 0 && m == opposite(static_cast<Move>(f.from))) continue;
        const Cell w = grid.step(f.cell, m);
        if (w == kNoCell) continue;
        if (tin[w] < 0) {
          tin[w] = timer++;
          stack.push_back({w, tin[w], 0, m});
        } else {
          f.low = std::min(f.low, tin[w]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (stack.empty()) break;
      Frame& parent = stack.back();
      parent.low = std::min(parent.low, done.low);
      if (done.low > tin[parent.cell]) {
        bridges[parent.cell] |= done.from;
        bridges[done.cell] |= opposite(static_cast<Move>(done.from));
      }
    }
  }
  if (regions != nullptr) *regions = roots;
  return bridges;
}

StrongComponents strong_components(const Grid& grid, const std::vector<std::uint8_t>& moves) {
  // Tarjan's algorithm. A visited cell without a label is still on the component stack, so no
  // separate on-stack flags are needed.
  const auto n = static_cast<Cell>(grid.size());
  StrongComponents out;
  out.label.assign(grid.size(), -1);
  std::vector<std::int32_t> index(grid.size(), -1);
  std::vector<Cell> tarjan;  // cells of components not yet finished
  std::vector<Frame> stack;
  tarjan.reserve(grid.free_count());
  stack.reserve(grid.free_count());
  std::int32_t timer = 0;
  for (Cell root = 0; root < n; ++root) {
    if (!grid.is_free(root) || index[root] >= 0) continue;
    index[root] = timer++;
    tarjan.push_back(root);
    stack.push_back({root, index[root], 0, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < kMoves.size()) {
        const Cell w = follow(grid, moves, f.cell, kMoves[f.next++]);
        if (w == kNoCell) continue;
        if (index[w] < 0) {
          index[w] = timer++;
          tarjan.push_back(w);
          stack.push_back({w, index[w], 0, 0});
        } else if (out.label[w] < 0) {
          f.low = std::min(f.low, index[w]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (!stack.empty()) stack.back().low = std::min(stack.back().low, done.low);
      if (done.low != index[done.cell]) continue;
      Cell w = kNoCell;
      do {
        w = tarjan.back();
        tarjan.pop_back();
        out.label[w] = out.count;
      } while (w != done.cell);
      ++out.count;
    }
  }
  return out;
}

std::vector<std::uint8_t> moves_between(const Grid& grid, std::vector<std::uint8_t> moves,
                                        const std::vector<std::uint8_t>& free) {
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (!free[c] || d == kNoCell || !free[d]) moves[c] &= static_cast<std::uint8_t>(~m);
    }
  }
  return moves;
}

}  // namespace tracs
