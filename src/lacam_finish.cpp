// The EdgeScheduler hands an unfinished run to LaCAM (lacam.hpp): same robots, same graph,
// starting from the configuration the scheduler's watchdog stopped at.
#include <algorithm>
#include <chrono>

#include "tracs/lacam.hpp"

namespace tracs {

FinishReport finish_with_lacam(const RoutingGraph& graph, const std::vector<Cell>& goals,
                               std::vector<std::vector<Cell>>& paths, const LacamOptions& options,
                               const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  FinishReport rep;
  const std::size_t n = goals.size();
  const bool vanish = options.variant == Variant::kVanish;
  std::int64_t last = 0;  // the prefix's last step
  for (const auto& p : paths) last = std::max<std::int64_t>(last, static_cast<std::int64_t>(p.size()) - 1);
  std::vector<Cell> here(n, kNoCell);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = paths[i];
    if (p.empty()) continue;
    const bool left = vanish && p.back() == goals[i];  // a vanish robot on its goal is gone
    if (vanish && !left && static_cast<std::int64_t>(p.size()) - 1 != last) {
      rep.status = PlanStatus::kInvalidPlan;  // a vanish prefix must be complete to continue it
      return rep;
    }
    if (!left) here[i] = p.back();
    rep.unfinished += here[i] != kNoCell && here[i] != goals[i];
  }
  rep.from_step = last;
  if (rep.unfinished == 0) return rep;
  rep.used = true;
  if (stop.time_up()) {
    rep.status = PlanStatus::kTimeLimit;
    return rep;
  }
  // The caller's deadline and what is left of its step limit.
  const std::int64_t left_steps = stop.max_steps() > 0 ? std::max<std::int64_t>(1, stop.max_steps() - last) : 0;
  double seconds = 0;
  if (stop.deadline()) {
    seconds = std::max(1e-6, std::chrono::duration<double>(*stop.deadline() - std::chrono::steady_clock::now()).count());
  }
  const Termination within(seconds, left_steps);
  LacamResult res = lacam_solve(graph, here, goals, options, within);
  rep.status = res.status;
  rep.stats = res.stats;
  if (res.status == PlanStatus::kSolved) {
    std::int64_t added = 0;
    for (std::size_t i = 0; i < n; ++i) {
      auto& p = paths[i];
      const auto& q = res.paths[i];
      if (q.empty()) continue;  // left the floor before the search
      if (!vanish) p.resize(static_cast<std::size_t>(last) + 1, p.back());
      p.insert(p.end(), q.begin() + 1, q.end());
      added = std::max<std::int64_t>(added, static_cast<std::int64_t>(q.size()) - 1);
    }
    rep.steps = added;
  }
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace tracs
