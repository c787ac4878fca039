// Holding in place (held_in_place.hpp).
#include "held_in_place.hpp"

#include <algorithm>

#include "dominator_cuts.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/rng.hpp"

namespace tracs::staging_detail {
namespace {

// Which of the free cells (free[c], the caller's, read at each sweep) a root cell reaches
// (from_root) and which reach it (to_root) over the graph's moves between free cells.
class Reach {
 public:
  Reach(const RoutingGraph& graph, const std::vector<std::uint8_t>& free) : g_(graph), free_(free) {}

  void sweep(Cell root) {
    for (const bool forward : {true, false}) {
      std::vector<std::uint8_t>& seen = forward ? from_root_ : to_root_;
      seen.assign(free_.size(), 0);
      const Grid& grid = g_.grid();
      queue_.assign(1, root);
      seen[root] = 1;
      for (std::size_t head = 0; head < queue_.size(); ++head) {
        const Cell c = queue_[head];
        for (Move m : kMoves) {
          const Cell d = grid.step(c, m);
          if (d == kNoCell || seen[d] || !free_[d] || !search_edge(g_, c, m, d, forward)) continue;
          seen[d] = 1;
          queue_.push_back(d);
        }
      }
    }
  }
  // A free cell: reached (in) or reaching (out). A blocked one: by one move from or to such a cell.
  bool way(Cell c, bool in) const {
    if (free_[c]) return (in ? from_root_[c] : to_root_[c]) != 0;
    const Grid& grid = g_.grid();
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d == kNoCell || !free_[d]) continue;
      if (in ? (from_root_[d] && (g_.moves(d) & opposite(m))) : (to_root_[d] && (g_.moves(c) & m)))
        return true;
    }
    return false;
  }

 private:
  const RoutingGraph& g_;
  const std::vector<std::uint8_t>& free_;
  std::vector<std::uint8_t> from_root_, to_root_;
  std::vector<Cell> queue_;
};

// The root: a cell of the largest strongly connected piece of the free cells that is no robot's
// start or goal, so it is never blocked (kNoCell if there is none).
Cell pick_root(const RoutingGraph& graph, const std::vector<std::uint8_t>& free, const Instance& inst) {
  const Grid& grid = graph.grid();
  const std::vector<std::uint8_t> moves = moves_between(grid, graph.move_mask(), free);
  const StrongComponents comp = strong_components(Grid(grid.width(), grid.height(), free), moves);
  std::vector<std::int32_t> size(static_cast<std::size_t>(comp.count), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (comp.label[c] >= 0) ++size[static_cast<std::size_t>(comp.label[c])];
  }
  if (size.empty()) return kNoCell;
  const auto hub = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::uint8_t> used(grid.size(), 0);
  for (std::size_t i = 0; i < inst.size(); ++i) used[inst.starts[i]] = used[inst.goals[i]] = 1;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (comp.label[c] == hub && !used[c]) return c;
  }
  return kNoCell;
}

// The ways the halves need: into and out of each holding cell, out of each start, into each
// goal. One flag each.
std::vector<std::uint8_t> needed_ways(const Reach& reach, const std::vector<Cell>& holding,
                                      const Instance& inst) {
  std::vector<std::uint8_t> ok;
  ok.reserve(2 * holding.size() + 2 * inst.size());
  for (const Cell h : holding) {
    ok.push_back(reach.way(h, true));
    ok.push_back(reach.way(h, false));
  }
  for (std::size_t i = 0; i < inst.size(); ++i) {
    ok.push_back(reach.way(inst.starts[i], false));
    ok.push_back(reach.way(inst.goals[i], true));
  }
  return ok;
}

// The greedy pass: candidates (goals in robot order, then spare cells, then starts) taken
// while they cut no needed way, checked a round at a time.
//
// Starts come last: a held start is blocked through the whole first half, the one with the
// long trips, while a spare cell is blocked only from when its robot gets there. On 307x927 at
// 20% (random 28,585, seed 1) the 1,631 held starts of the order goals, starts, spare cells
// (702 beside a shelf, 662 in one-wide aisles) made that half 5,147 steps long; with them
// simply absent (a scratch build) it took 2,118. Goals, spare cells, starts: no start held,
// first half 2,349 steps, flowtime 60.4M instead of 147.4M, planning 22 s instead of 43 s;
// on 207x457 at 20% 8.56M instead of 9.15M (80 held starts before).
class InPlace {
  // The spare cells in a fixed shuffled order: in scan order a round's batch is a run of
  // neighbours that cut ways together, and the halving keeps few of them (307x927 at 20%, a
  // scratch build: 418 rounds and 29.8 s over the spare cells, against 59 and 4.0 s).
  static constexpr std::uint64_t kSpareOrderSeed = 1;

 public:
  InPlace(const RoutingGraph& graph, const std::vector<std::int32_t>& slot, const Instance& inst)
      : graph_(graph), inst_(inst), free_(graph.grid().size(), 0), reach_(graph, free_) {
    const Grid& grid = graph.grid();
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      free_[c] = grid.is_free(c) && slot[c] < 0 ? 1 : 0;
      if (slot[c] >= 0) holding_.push_back(c);
    }
    in_batch_.assign(grid.size(), 0);
    root_ = pick_root(graph, free_, inst);
    if (root_ == kNoCell) return;
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      if (free_[c] && c != root_) spare_.push_back(c);
    }
    Rng(kSpareOrderSeed).shuffle(spare_);
    reach_.sweep(root_);
    // A way the holding cells already cut may stay cut; no other may be lost.
    base_ = needed_ways(reach_, holding_, inst);
    need_in_.assign(grid.size(), 0);
    need_out_.assign(grid.size(), 0);
    for (std::size_t k = 0; k < holding_.size(); ++k) {
      need_in_[holding_[k]] = base_[2 * k];
      need_out_[holding_[k]] = base_[2 * k + 1];
    }
    for (std::size_t i = 0, o = 2 * holding_.size(); i < inst.size(); ++i) {
      need_out_[inst.starts[i]] |= base_[o + 2 * i];
      need_in_[inst.goals[i]] |= base_[o + 2 * i + 1];
    }
  }
  bool ready() const { return root_ != kNoCell; }
  std::size_t candidates() const { return 2 * inst_.size() + spare_.size(); }
  // Robot and cell of candidate j: goals, then spare cells (robot kNone), then starts.
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::pair<std::size_t, Cell> candidate(std::size_t j) const {
    const std::size_t n = inst_.size();
    if (j < n) return {j, inst_.goals[j]};
    if (j < n + spare_.size()) return {kNone, spare_[j - n]};
    const std::size_t i = j - n - spare_.size();
    return {i, inst_.starts[i]};
  }
  const std::vector<Cell>& extra() const { return extra_; }

  // One round from candidate `next`, taking at most `want`: the candidates that cut nothing
  // alone by the dominator trees; two of them may cut a way together, so a sweep checks them,
  // and on a cut the longest prefix that cuts nothing stays (found by halving). Blocking only
  // adds cuts, so a candidate that cuts stays out for good. Returns the candidate to go on from.
  std::size_t round(std::size_t next, std::size_t want, std::vector<Cell>& out) {
    const std::size_t first_start = inst_.size() + spare_.size();
    if (next >= first_start && !first_half_) enter_start_phase(out);
    const std::vector<std::uint8_t> cut_in = cutting_cells(graph_, free_, root_, need_in_, true);
    const std::vector<std::uint8_t> cut_out = cutting_cells(graph_, free_, root_, need_out_, false);
    batch_.clear();
    std::size_t j = next;
    for (; j < candidates() && batch_.size() < want; ++j) {
      if (j == first_start && !first_half_) break;  // starts are checked apart, next round
      const auto [i, c] = candidate(j);
      if (!free_[c] || cut_in[c] == kCuts || cut_out[c] == kCuts) continue;
      // A spare cell becomes a holding cell: it needs its ways in and out.
      if (i == kNone ? cut_in[c] == kUnreached || cut_out[c] == kUnreached : out[i] != kNoCell) continue;
      if (in_batch_[c]) continue;  // one robot's goal may be another's start, or a spare cell
      in_batch_[c] = 1;
      batch_.push_back(j);
    }
    for (const std::size_t b : batch_) in_batch_[candidate(b).second] = 0;
    if (batch_.empty()) return j == first_start && !first_half_ ? j : candidates();
    std::size_t keep = batch_.size();
    if (!intact_with(keep)) {
      std::size_t lo = 1, hi = keep - 1;  // the first cuts nothing alone
      while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (intact_with(mid))
          lo = mid;
        else
          hi = mid - 1;
      }
      keep = lo;
      j = batch_[keep];  // looked at again next round
    }
    block_first(keep, true);
    for (std::size_t b = 0; b < keep; ++b) {
      const auto [i, c] = candidate(batch_[b]);
      if (i != kNone) {
        out[i] = c;
        if (first_half_) need_out_[c] = 0;  // the robot sits on it: no way out needed
        continue;
      }
      extra_.push_back(c);
      need_in_[c] = need_out_[c] = 1;
    }
    return j;
  }

 private:
  void block_first(std::size_t k, bool on) {
    for (std::size_t b = 0; b < k; ++b) {
      const auto [i, c] = candidate(batch_[b]);
      free_[c] = on ? 0 : 1;
      if (first_half_) base_[start_entry(i)] = on ? 0 : start_need_[i];
    }
  }
  std::size_t start_entry(std::size_t i) const { return 2 * holding_.size() + 2 * i; }

  // A robot that holds its start sits out the first half only: the second half moves it, so its
  // cell is blocked only while the first half needs its ways: into each holding cell, spare
  // cell and held goal, out of each start still to leave. From here on only those count (the
  // second half's were kept by every cell taken before). Stress seed 925 (irregular, 213
  // robots on a 70x35 map of one-cell pockets, no lattice cell) fell one cell short without.
  void enter_start_phase(const std::vector<Cell>& out) {
    first_half_ = true;
    std::fill(need_out_.begin(), need_out_.end(), 0);
    for (std::size_t k = 0; k < holding_.size(); ++k) base_[2 * k + 1] = 0;
    start_need_.assign(inst_.size(), 0);
    for (std::size_t i = 0; i < inst_.size(); ++i) {
      const std::size_t o = start_entry(i);
      start_need_[i] = base_[o];
      need_out_[inst_.starts[i]] |= base_[o];
      if (out[i] == inst_.goals[i]) continue;  // a held goal is filled in the first half
      base_[o + 1] = 0;
      need_in_[inst_.goals[i]] = 0;
    }
    for (const Cell h : holding_) need_in_[h] = 1;
    for (const Cell c : extra_) need_in_[c] = 1;
    for (std::size_t i = 0; i < inst_.size(); ++i) {
      if (out[i] == inst_.goals[i]) need_in_[inst_.goals[i]] = 1;
    }
  }
  // With the first k of the batch blocked, no needed way is lost (they are unblocked again).
  bool intact_with(std::size_t k) {
    block_first(k, true);
    reach_.sweep(root_);
    const std::vector<std::uint8_t> now = needed_ways(reach_, holding_, inst_);
    bool intact = true;
    for (std::size_t x = 0; x < now.size() && intact; ++x) intact = !base_[x] || now[x];
    const auto ways = [&](Cell c) { return reach_.way(c, true) && (first_half_ || reach_.way(c, false)); };
    intact = intact && std::all_of(extra_.begin(), extra_.end(), ways);
    for (std::size_t b = 0; b < k && intact; ++b) {
      const auto [i, c] = candidate(batch_[b]);
      intact = i != kNone || ways(c);
    }
    block_first(k, false);
    return intact;
  }

  const RoutingGraph& graph_;
  const Instance& inst_;
  std::vector<Cell> holding_;
  std::vector<std::uint8_t> free_, base_, need_in_, need_out_, in_batch_;
  bool first_half_ = false;               // checking starts: the first half's ways only
  std::vector<std::uint8_t> start_need_;  // base_'s flag of each robot's way out of its start
  Reach reach_;
  Cell root_ = kNoCell;
  std::vector<Cell> spare_, extra_;
  std::vector<std::size_t> batch_;
};

}  // namespace

std::size_t hold_in_place(const RoutingGraph& graph, const std::vector<std::int32_t>& slot,
                          std::size_t free_slots, const Instance& inst, const Termination& stop,
                          std::vector<Cell>& out, std::vector<Cell>& extra) {
  std::size_t without = 0;
  for (const Cell c : out) without += c == kNoCell;
  if (without <= free_slots) return without;
  InPlace pass(graph, slot, inst);
  if (!pass.ready()) return without;
  const auto slots = [&] { return free_slots + pass.extra().size(); };
  for (std::size_t next = 0; without > slots() && next < pass.candidates() && !stop.time_up();) {
    next = pass.round(next, without - slots(), out);
    without = static_cast<std::size_t>(std::count(out.begin(), out.end(), kNoCell));
  }
  extra = pass.extra();
  return without;
}

}  // namespace tracs::staging_detail
