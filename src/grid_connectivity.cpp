#include "tracs/grid_connectivity.hpp"

#include <algorithm>

namespace tracs {

namespace {

struct Frame {
  Cell cell;
  std::uint8_t next;  // index into kMoves of the next neighbour to try
  std::uint8_t from;  // move that led here from the parent (0 for roots)
};

}  // namespace

std::vector<std::uint8_t> bridge_moves(const Grid& grid) {
  // Tarjan's bridge search: a tree link (p, v) is a bridge when no back link from v's subtree
  // reaches p or above (low[v] > tin[p]). The grid has no parallel links, so skipping the
  // parent link by direction is exact.
  const auto n = static_cast<Cell>(grid.size());
  std::vector<std::uint8_t> bridges(grid.size(), 0);
  std::vector<std::int32_t> tin(grid.size(), -1);
  std::vector<std::int32_t> low(grid.size(), 0);
  std::vector<Frame> stack;
  std::int32_t timer = 0;
  for (Cell root = 0; root < n; ++root) {
    if (!grid.is_free(root) || tin[root] >= 0) continue;
    tin[root] = low[root] = timer++;
    stack.push_back({root, 0, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < kMoves.size()) {
        const Move m = kMoves[f.next++];
        if (f.from != 0 && m == opposite(static_cast<Move>(f.from))) continue;
        const Cell w = grid.step(f.cell, m);
        if (w == kNoCell) continue;
        if (tin[w] < 0) {
          tin[w] = low[w] = timer++;
          stack.push_back({w, 0, m});
        } else {
          low[f.cell] = std::min(low[f.cell], tin[w]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (stack.empty()) break;
      const Cell p = stack.back().cell;
      low[p] = std::min(low[p], low[done.cell]);
      if (low[done.cell] > tin[p]) {
        bridges[p] |= done.from;
        bridges[done.cell] |= opposite(static_cast<Move>(done.from));
      }
    }
  }
  return bridges;
}

StrongComponents strong_components(const Grid& grid, const std::vector<std::uint8_t>& moves) {
  const auto n = static_cast<Cell>(grid.size());
  StrongComponents out;
  out.label.assign(grid.size(), -1);
  std::vector<std::int32_t> index(grid.size(), -1);
  std::vector<std::int32_t> low(grid.size(), 0);
  std::vector<std::uint8_t> on_stack(grid.size(), 0);
  std::vector<Cell> tarjan;  // cells of components not yet finished
  std::vector<Frame> stack;
  std::int32_t timer = 0;
  for (Cell root = 0; root < n; ++root) {
    if (!grid.is_free(root) || index[root] >= 0) continue;
    index[root] = low[root] = timer++;
    tarjan.push_back(root);
    on_stack[root] = 1;
    stack.push_back({root, 0, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < kMoves.size()) {
        const Cell w = follow(grid, moves, f.cell, kMoves[f.next++]);
        if (w == kNoCell) continue;
        if (index[w] < 0) {
          index[w] = low[w] = timer++;
          tarjan.push_back(w);
          on_stack[w] = 1;
          stack.push_back({w, 0, 0});
        } else if (on_stack[w]) {
          low[f.cell] = std::min(low[f.cell], index[w]);
        }
        continue;
      }
      const Cell v = f.cell;
      stack.pop_back();
      if (!stack.empty()) low[stack.back().cell] = std::min(low[stack.back().cell], low[v]);
      if (low[v] != index[v]) continue;
      Cell w = kNoCell;
      do {
        w = tarjan.back();
        tarjan.pop_back();
        on_stack[w] = 0;
        out.label[w] = out.count;
      } while (w != v);
      ++out.count;
    }
  }
  return out;
}

}  // namespace tracs
