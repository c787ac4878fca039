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
  seen_[from] = stamp_;
  cost_[from] = 0;
  steps_[from] = 0;
  parent_[from] = kNoCell;
  const int h0 = std::abs(from % width_ - tx) + std::abs(from / width_ - ty);
  open_.reset(h0);
  open_.push(h0, from);
  while (!open_.empty()) {
    const Cell c = open_.pop().item;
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
      open_.push(static_cast<std::int64_t>(g) + std::abs(nx - tx) + std::abs(ny - ty), n);
    }
  }
  if (closed_[to] != stamp_) return false;
  for (Cell c = to; c != kNoCell; c = parent_[c]) out.push_back(c);
  std::reverse(out.begin(), out.end());
  return true;
}

}  // namespace tracs
