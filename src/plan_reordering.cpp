// Plan reordering (plan_reordering.hpp): the replay of visit_replay.hpp with a visit order
// that switches.
#include "tracs/plan_reordering.hpp"

#include <algorithm>
#include <utility>

#include "visit_replay.hpp"

namespace tracs {
namespace {

using replay_detail::Visits;

// Each cell's visits as a doubly linked list, and the checks that keep the dependencies
// acyclic. Event v (robot robot[v] enters node v) waits for v - 1 and for the previous
// visitor of cells[v] to enter its next node; only events not yet replayed matter.
class SwitchableOrder {
 public:
  SwitchableOrder(const Visits& vs, std::vector<std::int32_t> pred, const std::vector<std::int32_t>& at)
      : vs_(vs), at_(at), prev_(std::move(pred)), next_(prev_.size(), -1), mark_(prev_.size(), 0) {
    for (std::size_t v = 0; v < prev_.size(); ++v) {
      if (prev_[v] >= 0) next_[static_cast<std::size_t>(prev_[v])] = static_cast<std::int32_t>(v);
    }
  }
  std::int32_t pred(std::int32_t v) const { return prev_[v]; }
  bool done(std::int32_t v) const { return at_[vs_.robot[v]] >= v; }

  // Node w's visit ahead of p's (p just before it), then w + k ahead of p + k while both
  // robots go on through the same cells in the same order. Kept when no cycle results.
  std::size_t try_switch(std::int32_t p, std::int32_t w, std::size_t budget, ReorderReport& report) {
    switched_.clear();
    roots_.clear();
    for (std::int32_t a = p, b = w;; ++a, ++b) {
      if (a > p && (vs_.last_of_robot(a - 1) || vs_.last_of_robot(b - 1))) break;
      if (vs_.cells[a] != vs_.cells[b] || next_[a] != b) break;
      if (vs_.last_of_robot(b)) break;  // b parks there: nothing may come after it
      roots_.insert(roots_.end(), {a, b});
      if (next_[b] >= 0) roots_.push_back(next_[b]);
      swap_adjacent(a, b);
      switched_.emplace_back(a, b);
    }
    if (switched_.empty()) return 0;
    ++report.checks;
    if (!acyclic_from(budget)) {
      for (auto it = switched_.rbegin(); it != switched_.rend(); ++it) swap_adjacent(it->second, it->first);
      return 0;
    }
    report.switches += switched_.size();
    return switched_.size();
  }

 private:
  // a just before b in their cell's list -> b just before a.
  void swap_adjacent(std::int32_t a, std::int32_t b) {
    const std::int32_t before = prev_[a], after = next_[b];
    if (before >= 0) next_[before] = b;
    prev_[b] = before;
    next_[b] = a;
    prev_[a] = b;
    next_[a] = after;
    if (after >= 0) prev_[after] = a;
  }
  // Events that wait for event y: y + 1, and the next visitor of the cell y leaves.
  std::int32_t successor(std::int32_t y, int k) const {
    if (k == 0) return vs_.last_of_robot(y) ? -1 : y + 1;
    return y > vs_.first[vs_.robot[y]] ? next_[y - 1] : -1;
  }
  // The graph was acyclic before the switches, so a new cycle runs through one of the nodes
  // whose waits changed (roots_): a depth-first search from them, at most `budget` nodes.
  bool acyclic_from(std::size_t budget) {
    stamp_ += 2;
    const std::uint32_t open = stamp_, closed = stamp_ + 1;
    std::size_t visited = 0;
    for (const std::int32_t root : roots_) {
      if (done(root) || mark_[root] == closed) continue;
      stack_.assign(1, {root, 0});
      mark_[root] = open;
      while (!stack_.empty()) {
        auto& [y, k] = stack_.back();
        if (k == 2) {
          mark_[y] = closed;
          stack_.pop_back();
          continue;
        }
        const std::int32_t z = successor(y, k++);
        if (z < 0 || done(z) || mark_[z] == closed) continue;
        if (mark_[z] == open || ++visited > budget) return false;
        mark_[z] = open;
        stack_.emplace_back(z, 0);
      }
    }
    return true;
  }

  const Visits& vs_;
  const std::vector<std::int32_t>& at_;
  std::vector<std::int32_t> prev_, next_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  std::vector<std::pair<std::int32_t, int>> stack_;
  std::vector<std::pair<std::int32_t, std::int32_t>> switched_;
  std::vector<std::int32_t> roots_;
};

// The sum and the largest of the robots' last entry steps: flowtime and makespan.
struct Finish {
  std::int64_t flowtime = 0, makespan = 0;
};
Finish finish_of(const Visits& vs, const std::vector<std::int32_t>& when) {
  Finish f;
  for (std::size_t r = 0; r + 1 < vs.first.size(); ++r) {
    if (vs.first[r + 1] == vs.first[r]) continue;
    const std::int64_t t = when[static_cast<std::size_t>(vs.first[r + 1] - 1)];
    f.flowtime += t;
    f.makespan = std::max(f.makespan, t);
  }
  return f;
}

}  // namespace

ReorderReport reorder_plan(std::vector<std::vector<Cell>>& paths, const ReorderOptions& options,
                           const Termination* stop) {
  ReorderReport report;
  const Visits vs = replay_detail::visits_of(paths);
  report.flowtime_before = report.flowtime_after = finish_of(vs, vs.entered).flowtime;
  std::vector<std::int32_t> at, when;
  SwitchableOrder order(vs, replay_detail::plan_order(vs), at);
  std::vector<std::int32_t> retry_at(paths.size(), 0);
  // Before each step: a robot whose next cell is free but waits for a visitor that has yet to
  // come goes first, past each such visitor in turn, while that keeps the order acyclic.
  constexpr int kMaxHops = 64;  // visitors one robot may pass at once
  const auto before = [&](std::size_t step, const std::vector<std::int32_t>& alive) {
    const auto now = static_cast<std::int32_t>(step);
    if (report.cut_short || (stop != nullptr && stop->time_up())) {
      report.cut_short = true;
      return;
    }
    for (const std::int32_t r : alive) {
      if (retry_at[r] > now) continue;
      const std::int32_t w = at[r] + 1;
      for (int hops = 0; hops < kMaxHops; ++hops) {
        const std::int32_t p = order.pred(w);
        if (p < 0 || at[vs.robot[p]] >= p) break;  // free, or its visitor is there or gone
        const std::int32_t pp = order.pred(p);
        if (pp >= 0 && at[vs.robot[pp]] == pp) break;  // the cell is taken
        if (order.try_switch(p, w, options.check_budget, report) == 0) {
          retry_at[r] = now + options.retry_steps;
          break;
        }
      }
    }
  };
  // Every step moves a robot, so a replay that ends takes at most one step per visit.
  const bool ended = options.check_budget > 0 && replay_detail::replay(
                                                     vs, [&](std::int32_t v) { return order.pred(v); },
                                                     before, vs.cells.size() + 1, at, when);
  if (!ended) return report;
  const Finish after = finish_of(vs, when);
  if (after.flowtime >= report.flowtime_before) return report;
  // Switches may lengthen the plan (by a step or two): never past the step limit.
  if (stop != nullptr && stop->max_steps() > 0 && after.makespan > stop->max_steps()) return report;
  report.flowtime_after = after.flowtime;
  report.improved = true;
  paths = replay_detail::paths_from(vs, when);
  return report;
}

}  // namespace tracs
