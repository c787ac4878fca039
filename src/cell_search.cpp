#include "tracs/cell_search.hpp"

#include <algorithm>
#include <cstdlib>

namespace tracs {

CellSearch::CellSearch(const RoutingGraph& graph)
    : graph_(&graph),
      width_(graph.grid().width()),
      cost_(graph.grid().size(), 0),
      steps_(graph.grid().size(), 0),
      parent_(graph.grid().size(), kNoCell),
      seen_(graph.grid().size(), 0),
      closed_(graph.grid().size(), 0) {}

bool CellSearch::find(Cell from, Cell to, const SearchCosts& costs, std::vector<Cell>& out,
                      std::size_t max_expansions) {
  out.clear();
  expansions_ = 0;
  const Grid& grid = graph_->grid();
  if (!grid.is_free(from) || !grid.is_free(to)) return false;
  if (++stamp_ == 0) {  // wrapped: forget every old mark
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    stamp_ = 1;
  }
  const int tx = to % width_;
  const int ty = to / width_;
  // Key: f in the high 32 bits, then the higher cost so far first: on the many equal-f cells of
  // a grid, the deeper one leads to the target instead of flooding the f-level.
  auto key = [](std::int64_t f, std::int32_t g) {
    return (static_cast<std::uint64_t>(f) << 32) | ~static_cast<std::uint32_t>(g);
  };
  // The min-heap's order: key, then cell id (deterministic ties).
  const auto after = [](const Open& a, const Open& b) {
    return a.key != b.key ? a.key > b.key : a.cell > b.cell;
  };
  heap_.clear();
  seen_[from] = stamp_;
  cost_[from] = 0;
  steps_[from] = 0;
  parent_[from] = kNoCell;
  heap_.push_back({key(std::abs(from % width_ - tx) + std::abs(from / width_ - ty), 0), from});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), after);
    const Cell c = heap_.back().cell;
    heap_.pop_back();
    if (closed_[c] == stamp_) continue;
    closed_[c] = stamp_;
    if (c == to) break;
    if (max_expansions != 0 && ++expansions_ > max_expansions) return false;
    const std::uint8_t moves = graph_->moves(c);
    // One division per expansion: the neighbours' distances to the target follow from c's.
    const int cx = c % width_;
    const int cy = c / width_;
    for (Move m : kMoves) {
      if (!(moves & m)) continue;
      const Cell n = grid.step(c, m);
      if (n == kNoCell || closed_[n] == stamp_) continue;
      std::int32_t extra = costs.penalty.empty() ? 0 : costs.penalty[n] * costs.penalty_scale;
      if (!costs.park_time.empty() && costs.park_time[n] <= costs.t0 + steps_[c] + 1) {
        extra += costs.park_penalty;
      }
      const std::int32_t g = cost_[c] + 1 + extra;
      if (seen_[n] == stamp_ && cost_[n] <= g) continue;
      seen_[n] = stamp_;
      cost_[n] = g;
      steps_[n] = steps_[c] + 1;
      parent_[n] = c;
      const int nx = cx + (m == kEast) - (m == kWest);
      const int ny = cy + (m == kSouth) - (m == kNorth);
      heap_.push_back({key(g + std::abs(nx - tx) + std::abs(ny - ty), g), n});
      std::push_heap(heap_.begin(), heap_.end(), after);
    }
  }
  if (closed_[to] != stamp_) return false;
  for (Cell c = to; c != kNoCell; c = parent_[c]) out.push_back(c);
  std::reverse(out.begin(), out.end());
  return true;
}

}  // namespace tracs
