// Plan reordering (plan_reordering.hpp): the replay of visit_replay.hpp with a visit order
// that switches.
#include "tracs/plan_reordering.hpp"

#include <algorithm>
#include <utility>

#include "switchable_order.hpp"
#include "visit_replay.hpp"

namespace tracs {
namespace {

using replay_detail::SwitchableOrder;
using replay_detail::Visits;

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
    if (!order.advance()) return;  // waits with a cycle other than rings: no valid plan has them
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
        const std::size_t moved = order.try_switch(p, w, options.check_budget, report.checks);
        report.switches += moved;
        if (moved == 0) {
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
