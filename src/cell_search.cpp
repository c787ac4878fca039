#include "tracs/cell_search.hpp"

#include <algorithm>
#include <cstdlib>

namespace tracs {

CellSearch::CellSearch(const RoutingGraph& graph)
    : graph_(&graph), width_(graph.grid().width()), node_(graph.grid().size()) {}

bool CellSearch::find(Cell from, Cell to, const SearchCosts& costs, std::vector<Cell>& out,
                      std::size_t max_expansions) {
  out.clear();
  expansions_ = 0;
  const Grid& grid = graph_->grid();
  if (!grid.is_free(from) || !grid.is_free(to)) return false;
  if (++stamp_ == 0) {  // wrapped: forget every old mark
    for (Node& v : node_) v.seen = v.closed = 0;
    stamp_ = 1;
  }
  const int tx = to % width_;
  const int ty = to / width_;
  node_[from] = Node{stamp_, 0, 0, 0, kNoCell};
  const int h0 = std::abs(from % width_ - tx) + std::abs(from / width_ - ty);
  open_.reset(h0);
  open_.push(h0, from);
  while (!open_.empty()) {
    const Cell c = open_.pop().item;
    Node& at = node_[c];
    if (at.closed == stamp_) continue;
    at.closed = stamp_;
    if (c == to) break;
    if (max_expansions != 0 && ++expansions_ > max_expansions) return false;
    const std::uint8_t moves = graph_->moves(c);
    // One division per expansion: the neighbours' distances to the target follow from c's.
    const int cx = c % width_;
    const int cy = c / width_;
    for (Move m : kMoves) {
      if (!(moves & m)) continue;
      const Cell n = grid.step(c, m);
      if (n == kNoCell) continue;
      Node& nb = node_[n];
      if (nb.closed == stamp_) continue;
      std::int32_t extra = costs.penalty.empty() ? 0 : costs.penalty[n] * costs.penalty_scale;
      if (!costs.park_time.empty() && costs.park_time[n] <= costs.t0 + at.steps + 1) {
        extra += costs.park_penalty;
      }
      const std::int32_t g = at.cost + 1 + extra;
      if (nb.seen == stamp_ && nb.cost <= g) continue;
      nb.seen = stamp_;
      nb.cost = g;
      nb.steps = at.steps + 1;
      nb.parent = c;
      const int nx = cx + (m == kEast) - (m == kWest);
      const int ny = cy + (m == kSouth) - (m == kNorth);
      open_.push(static_cast<std::int64_t>(g) + std::abs(nx - tx) + std::abs(ny - ty), n);
    }
  }
  if (node_[to].closed != stamp_) return false;
  for (Cell c = to; c != kNoCell; c = node_[c].parent) out.push_back(c);
  std::reverse(out.begin(), out.end());
  return true;
}

}  // namespace tracs
