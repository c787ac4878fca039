#include "local_access.hpp"

#include <algorithm>

namespace tracs {

void LocalSearch::run(const RoutingGraph& g, Cell origin, bool forward, Cell target, int k, int radius,
                      std::uint64_t& expansions) {
  const Grid& grid = g.grid();
  if (stamp_.size() != grid.size()) {
    stamp_.assign(grid.size(), 0);
    parent_.assign(grid.size(), kNoCell);
    dist_.assign(grid.size(), 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  forward_ = forward;
  found_.clear();
  queue_.clear();
  target_dist_ = -1;
  stamp_[origin] = generation_;
  parent_[origin] = kNoCell;
  dist_[origin] = 0;
  if (g.is_junction(origin)) {  // already on the graph: every route leaves from here
    found_.push_back({origin, 0});
    return;
  }
  queue_.push_back(origin);
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const Cell c = queue_[head];
    const int d = dist_[c];
    if (d >= radius && !found_.empty()) break;  // BFS order: all later cells are as far
    ++expansions;
    for (Move m : kMoves) {
      const Cell n = grid.step(c, m);
      if (n == kNoCell || stamp_[n] == generation_) continue;
      if (forward ? !g.allows(c, n) : !g.allows(n, c)) continue;
      stamp_[n] = generation_;
      parent_[n] = c;
      dist_[n] = d + 1;
      if (n == target) target_dist_ = d + 1;
      if (g.is_junction(n)) {
        found_.push_back({n, d + 1});
        if (static_cast<int>(found_.size()) >= k) return;
      } else {
        queue_.push_back(n);
      }
    }
  }
}

void LocalSearch::append_leg(Cell c, bool skip_first, std::vector<Cell>& out) const {
  if (forward_) {
    const std::size_t begin = out.size();
    for (Cell x = c; x != kNoCell; x = parent_[x]) out.push_back(x);
    std::reverse(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end());
  } else {
    for (Cell x = skip_first ? parent_[c] : c; x != kNoCell; x = parent_[x]) out.push_back(x);
  }
}

}  // namespace tracs
