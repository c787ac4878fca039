// The EdgeScheduler hands an unfinished run to LaCAM (lacam.hpp): same robots, same graph,
// starting from the configuration the scheduler's watchdog stopped at.
//
// Stage by stage: each search ends as soon as every robot at rest when it began is at rest
// again and at least one more is. Asking for all robots at once fails on jams that a sequence
// of small steps clears (warehouse-10-20-10-2-1, N = 1000).
#include <algorithm>
#include <chrono>

#include "lacam_store.hpp"
#include "tracs/lacam.hpp"

namespace tracs {
namespace {

std::int64_t last_step(const std::vector<std::vector<Cell>>& paths) {
  std::int64_t last = 0;
  for (const auto& p : paths) last = std::max<std::int64_t>(last, static_cast<std::int64_t>(p.size()) - 1);
  return last;
}

// Appends a search's paths (which start at step `last`) to the prefix.
void append(std::vector<std::vector<Cell>>& paths, const std::vector<std::vector<Cell>>& more,
            std::int64_t last, bool vanish) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& q = more[i];
    if (q.empty()) continue;  // left the floor before the search
    auto& p = paths[i];
    if (!vanish) p.resize(static_cast<std::size_t>(last) + 1, p.back());
    p.insert(p.end(), q.begin() + 1, q.end());
  }
}

void account(FinishReport& rep, const LacamResult& res) {
  rep.stats.nodes += res.stats.nodes;
  rep.stats.expansions += res.stats.expansions;
  rep.stats.revisits += res.stats.revisits;
  ++rep.stages;
}

}  // namespace

FinishReport finish_with_lacam_in(lacam::Store& store, const RoutingGraph& graph,
                                  const std::vector<Cell>& goals, std::vector<std::vector<Cell>>& paths,
                                  const LacamOptions& options, const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  FinishReport rep;
  const std::size_t n = goals.size();
  const bool vanish = options.variant == Variant::kVanish;
  rep.from_step = last_step(paths);
  LacamOptions stage = options;
  stage.required.assign(n, 0);
  stage.extra = 1;
  // Each stage leaves strictly more robots at rest, so there are at most n of them.
  bool done = false;
  for (std::size_t round = 0; round <= n; ++round) {
    const std::int64_t last = last_step(paths);
    std::vector<Cell> here(n, kNoCell);
    std::size_t unfinished = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = paths[i];
      if (p.empty()) continue;
      const bool left = vanish && p.back() == goals[i];  // a vanish robot on its goal is gone
      if (vanish && !left && static_cast<std::int64_t>(p.size()) - 1 != last) {
        rep.status = PlanStatus::kInvalidPlan;  // a vanish prefix must be complete to go on
        return rep;
      }
      if (!left) here[i] = p.back();
      const bool rest = here[i] == kNoCell || here[i] == goals[i];
      stage.required[i] = rest;
      unfinished += !rest;
    }
    if (round == 0) rep.unfinished = unfinished;
    if (unfinished == 0) {
      done = true;
      break;
    }
    rep.used = true;
    if (stop.time_up()) {
      rep.status = PlanStatus::kTimeLimit;
      break;
    }
    // The caller's deadline and what is left of its step limit.
    const std::int64_t left_steps =
        stop.max_steps() > 0 ? std::max<std::int64_t>(1, stop.max_steps() - last) : 0;
    double seconds = 0;
    if (stop.deadline()) {
      seconds = std::max(
          1e-6, std::chrono::duration<double>(*stop.deadline() - std::chrono::steady_clock::now()).count());
    }
    LacamResult res = lacam_solve_in(store, graph, here, goals, stage, Termination(seconds, left_steps));
    account(rep, res);
    rep.status = res.status;
    if (res.status != PlanStatus::kSolved) break;
    append(paths, res.paths, last, vanish);
    if (last_step(paths) == last) {  // cannot happen (the start is never a stage's target)
      rep.status = PlanStatus::kNoProgress;
      break;
    }
  }
  if (!done && rep.status == PlanStatus::kSolved) rep.status = PlanStatus::kNoProgress;
  rep.steps = last_step(paths) - rep.from_step;
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

FinishReport finish_with_lacam(const RoutingGraph& graph, const std::vector<Cell>& goals,
                               std::vector<std::vector<Cell>>& paths, const LacamOptions& options,
                               const Termination& stop) {
  lacam::Store store;  // the stages reuse one search's blocks
  return finish_with_lacam_in(store, graph, goals, paths, options, stop);
}

}  // namespace tracs
