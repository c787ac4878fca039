// Safe-interval path planning for one robot (space_time_search.hpp).
#include "space_time_search.hpp"

#include <algorithm>
#include <limits>

namespace tracs::improve_detail {
namespace {

using Stays = std::vector<OccupancyTable::Stay>;

// Safe interval k of a cell lies between its stays k - 1 and k.
std::int32_t interval_begin(const Stays& s, std::size_t k) {
  if (k == 0) return 0;
  return s[k - 1].last == kForever ? kForever : s[k - 1].last + 1;
}
std::int32_t interval_end(const Stays& s, std::size_t k) { return k == s.size() ? kForever : s[k].first - 1; }

}  // namespace

std::int32_t& SpaceTimeSearch::node_at(std::int32_t v, std::int32_t interval) {
  CellSlot& c = cells_[static_cast<std::size_t>(v)];
  if (c.stamp != search_) {
    c.stamp = search_;
    c.head = -1;
  }
  std::int32_t e = c.head;
  while (e >= 0 && entries_[static_cast<std::size_t>(e)].interval != interval) {
    e = entries_[static_cast<std::size_t>(e)].next;
  }
  if (e < 0) {
    e = static_cast<std::int32_t>(entries_.size());
    entries_.push_back({interval, -1, c.head});
    c.head = e;
  }
  return entries_[static_cast<std::size_t>(e)].node;
}

void SpaceTimeSearch::clear_nodes() {
  entries_.clear();
  if (cells_.empty()) cells_.assign(static_cast<std::size_t>(moves_->size()), CellSlot{});
  if (++search_ == 0) {  // wrapped: no stamp may match a past search
    for (CellSlot& c : cells_) c.stamp = 0;
    search_ = 1;
  }
}

void SpaceTimeSearch::to_focal(Open o) {
  if (q_.widen) o.key = o.key << 32 | o.key >> 32;  // h above, f below
  focal_.push_back(o);
  std::push_heap(focal_.begin(), focal_.end(), Later{});
}

void SpaceTimeSearch::enqueue(std::int32_t v, std::int32_t k, std::int32_t t, std::int32_t parent) {
  nodes_.push_back({v, k, t, parent, false});
  const auto key = static_cast<std::uint64_t>(f_of(v, t)) << 32 | q_.d[v];
  const Open o{key, t, static_cast<std::int32_t>(nodes_.size() - 1)};
  if (f_part(o) <= q_.bound) {
    to_focal(o);
    return;
  }
  open_.push_back(o);
  std::push_heap(open_.begin(), open_.end(), Later{});
}

void SpaceTimeSearch::raise(std::int32_t to) {
  q_.bound = to;
  q_.bound_from = expanded_;
  while (!open_.empty() && f_part(open_.front()) <= q_.bound) {
    std::pop_heap(open_.begin(), open_.end(), Later{});
    to_focal(open_.back());
    open_.pop_back();
  }
}

void SpaceTimeSearch::push(std::int32_t v, std::int32_t k, std::int32_t t, std::int32_t parent) {
  std::int32_t& at = node_at(v, k);
  if (at >= 0) {
    Node& old = nodes_[static_cast<std::size_t>(at)];
    if (old.t <= t) return;
    old.dead = true;  // reached earlier now
  }
  at = static_cast<std::int32_t>(nodes_.size());
  enqueue(v, k, t, parent);
}

void SpaceTimeSearch::trace(const Node& n, std::int32_t start, std::int32_t from, DensePath& out) const {
  out.assign(static_cast<std::size_t>(n.t) + 1, n.v);
  // Backwards: each node's cell from its arrival until the step before the next node's.
  for (std::int32_t i = n.parent, until = n.t - 1; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) {
    const Node& x = nodes_[static_cast<std::size_t>(i)];
    std::fill(out.begin() + x.t, out.begin() + until + 1, x.v);
    until = x.t - 1;
  }
  std::fill(out.begin(), out.begin() + from, start);
}

void SpaceTimeSearch::expand(std::int32_t node, std::int32_t leave_by) {
  const Node n = nodes_[static_cast<std::size_t>(node)];
  const OccupancyTable& occ = *q_.occ;
  const GoalDistances::Lazy& dist = *q_.dist;
  const std::int32_t horizon = q_.horizon;
  const Stays& here = occ.stays(n.v);
  // The next cells' stays and distances, read below, are mostly cache misses on large fleets:
  // asked for at once, they arrive together (random-1, N = 1000, 2,000 neighbourhoods: 3% less
  // time, the same plan).
  for (std::int32_t w : moves_->out(n.v)) {
    __builtin_prefetch(occ.stays(w).data());
    __builtin_prefetch(dist.data() + w);
    __builtin_prefetch(cells_.data() + w);
  }
  std::int32_t resume = kForever;  // the first step at which a later interval next door opens
  for (std::int32_t w : moves_->out(n.v)) {
    if (dist.at(w) == GoalDistances::kUnreachable) continue;
    const Stays& there = occ.stays(w);
    // The first safe interval of w the robot can still get into from v. The later ones need a
    // longer wait on v: they come from the robot waiting on v (below), so that a busy cell's
    // hundreds of intervals do not flood the open list and no way is lost. Trying only a few
    // of them at once instead made the search miss long waits and run into its bound
    // (207x457 preset, 4,976 robots: 369 of 5,953 searches, 72% of all states).
    const std::size_t k = occ.first_after(w, n.t + 1, cells_[static_cast<std::size_t>(w)].hint);
    const std::int32_t begin = interval_begin(there, k);
    const std::int32_t arrive = std::max(n.t + 1, begin);
    if (begin == kForever || arrive > leave_by + (leave_by == kForever ? 0 : 1) ||
        f_of(w, arrive) > horizon) {
      continue;
    }
    if (k < there.size()) {  // interval k + 1 opens later: leave v just before it
      const std::int32_t next = interval_begin(there, k + 1);
      if (next != kForever && next - 1 <= leave_by) resume = std::min(resume, next - 1);
    }
    if (arrive > interval_end(there, k)) continue;
    // A swap: the robot whose stay on w ends as the robot gets there would come to v, and v
    // is not free then only when the robot leaves at the end of its interval.
    if (arrive == begin && k > 0 && leave_by != kForever && arrive == leave_by + 1 &&
        there[k - 1].robot == here[static_cast<std::size_t>(n.interval)].robot) {
      continue;
    }
    push(w, static_cast<std::int32_t>(k), arrive, node);
  }
  // The robot still on v at that step: a state of its own (not the interval's earliest, so not
  // in node_at), expanded when its turn comes like any other.
  if (resume != kForever && resume > n.t && f_of(n.v, resume) <= horizon) {
    enqueue(n.v, n.interval, resume, node);
  }
}

bool SpaceTimeSearch::plan(const OccupancyTable& occ, const GoalDistances::Lazy& dist, std::int32_t start,
                           std::int32_t goal, const SearchLimits& limits, DensePath& out, std::int32_t from) {
  nodes_.clear();
  open_.clear();
  focal_.clear();
  clear_nodes();
  expanded_ = 0;
  // The earliest step the robot can park (leave at once, under `vanish`).
  const std::int32_t ready = limits.vanish ? 0 : occ.free_from(goal);
  if (dist.at(start) == GoalDistances::kUnreachable || ready > limits.horizon) return false;
  if (from < 0 || occ.occupant(start, from) >= 0) return false;
  const bool widen = limits.widen_after > 0;
  q_ = Query{.occ = &occ,
             .dist = &dist,
             .d = dist.data(),
             .horizon = limits.horizon,
             .ready = ready,
             .widen = widen,
             .bound = widen ? -1 : std::numeric_limits<std::int32_t>::max(),  // exact: all in focal_
             .bound_from = 0};
  push(start, static_cast<std::int32_t>(occ.first_after(start, from)), from, -1);
  while (expanded_ < limits.max_expansions) {
    if (focal_.empty()) {
      if (open_.empty()) break;
      raise(f_part(open_.front()));
    } else if (widen && expanded_ - q_.bound_from >= limits.widen_after) {
      raise(q_.bound == std::numeric_limits<std::int32_t>::max() ? q_.bound : q_.bound + 1);
    }
    std::pop_heap(focal_.begin(), focal_.end(), Later{});
    const Open top = focal_.back();
    focal_.pop_back();
    const Node& n = nodes_[static_cast<std::size_t>(top.node)];
    if (n.dead) continue;
    // The last step the robot may stay on n.v.
    const std::int32_t leave_by = interval_end(occ.stays(n.v), static_cast<std::size_t>(n.interval));
    if (n.v == goal && (leave_by == kForever || limits.vanish)) {
      trace(n, start, from, out);
      return true;
    }
    ++expanded_;
    expand(top.node, leave_by);
  }
  return false;
}

}  // namespace tracs::improve_detail
