// Plan improvement by large neighbourhood search (plan_improvement.hpp).
#include "tracs/plan_improvement.hpp"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <exception>
#include <memory>
#include <thread>

#include "lns.hpp"
#include "staged_replan.hpp"

namespace tracs {
namespace {

using improve_detail::Choice;
using improve_detail::DensePath;
using improve_detail::Lns;
using improve_detail::search_horizon;
using Clock = std::chrono::steady_clock;

constexpr double kTraceMs = 50;  // the anytime profile's spacing
// Distance tables kept (shared out among the searchers); past it each search fills one
// scratch table again.
constexpr std::size_t kDistanceBytes = std::size_t{256} << 20;

// A first guess at the replanning's time, from where it was measured (session 22): about
// 145 ms for 1,000 robots on 5,699 cells (warehouse-10-20-10-2-1), 25 ns per robot and cell;
// 4.8 s for 4,976 robots on the 49,755 cells of the 207x457 preset, 20 ns. It is skipped when
// the guess is far past its share of the time: on 307x927 with 20,000 robots and --improve 5,
// setting up its table alone took 1.3 s of the 5 (the search then made 153 neighbourhoods, 236
// without).
double replan_guess_ms(std::size_t robots, std::int32_t cells) {
  return 2.5e-5 * static_cast<double>(robots) * static_cast<double>(cells);
}

double since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// When to stop: after the iterations, at the budget, or at the deadline of `stop`.
struct Limits {
  const ImproveOptions& options;
  const Termination* stop;
  bool timed;  // by the budget, which ends at `until`
  Clock::time_point until;
  bool reached(ImproveReport& report) const {
    if (!timed && options.iterations == 0) return true;
    if (options.iterations > 0 && report.iterations >= options.iterations) return true;
    if (stop != nullptr && stop->time_up()) {
      report.cut_short = true;
      return true;
    }
    return timed && Clock::now() >= until;
  }
};

// The flowtime (a sum over every robot) only when the trace takes a point.
void note_gain(Clock::time_point t0, const Lns& plan, ImproveReport& report) {
  ++report.accepted;
  const double at = since(t0);
  if (at >= report.trace.back().first + kTraceMs) report.trace.emplace_back(at, plan.flowtime());
}

void run_serial(Lns& lns, const Limits& limits, Clock::time_point t0, ImproveReport& report) {
  while (!limits.reached(report)) {
    ++report.iterations;
    if (lns.iterate(report)) note_gain(t0, lns, report);
  }
}

// Rounds of several searchers, each on its own copy of the plan: the first chooses a few
// neighbourhoods per searcher (no robot in two), all replan theirs at once, then the first
// takes the others' gains in, in order, where their paths still fit, and every copy ends the
// round with the same plan. Deterministic for a seed and a number of threads when bounded by
// iterations.
struct Proposal {
  std::vector<std::int32_t> group;
  std::vector<DensePath> old;
  Choice choice;
  std::int64_t gain = 0;
  std::size_t expanded = 0;
  bool kept = false;
};

// Proposal q belongs to searcher q % n. Every proposal's gain is taken in, in order, where its
// paths still fit; then every copy gets the same plan as the first searcher's.
void commit_round(std::vector<std::unique_ptr<Lns>>& w, std::vector<Proposal>& props, std::size_t used,
                  Clock::time_point t0, ImproveReport& report) {
  const std::size_t n = w.size();
  Lns& master = *w[0];
  std::vector<DensePath> fresh;
  for (std::size_t q = 0; q < used; ++q) {
    Proposal& p = props[q];
    if (p.group.empty()) continue;  // every robot was taken this round (tiny fleets)
    ++report.iterations;
    if (q % n == 0 || p.gain <= 0) {
      p.kept = p.gain > 0;  // the first searcher's copy is the plan
    } else {
      fresh.clear();
      for (std::int32_t r : p.group) fresh.push_back(w[q % n]->path(r));
      p.kept = master.try_commit(p.group, fresh);
    }
    // From the gain the searcher found, kept or not: a refusal says that another proposal of
    // the round came first, not that this choice was poor (random-1..8 after 12,000
    // neighbourhoods with two searchers: 0.35% less flowtime in all, 5 of 8 shorter).
    master.learn(p.choice, p.gain, p.group.size(), p.expanded);
    if (p.kept) {
      ++report.accepted_by[p.choice.rule];
      report.accepted_small_cap += p.choice.small_cap;
      note_gain(t0, master, report);
    }
  }
  for (std::size_t j = 1; j < n; ++j) {  // the same plan in every copy (the groups are disjoint)
    for (std::size_t q = 0; q < used; ++q) {
      const Proposal& p = props[q];
      if (q % n == j && p.gain > 0 && !p.kept) {
        for (std::size_t k = 0; k < p.group.size(); ++k) w[j]->set_path(p.group[k], p.old[k]);
      } else if (q % n != j && p.kept) {
        for (std::int32_t r : p.group) w[j]->set_path(r, master.path(r));
      }
    }
  }
}

void run_rounds(std::vector<std::unique_ptr<Lns>>& w, std::size_t robots, const Limits& limits,
                Clock::time_point t0, ImproveReport& report) {
  const std::size_t n = w.size();
  // A few neighbourhoods per searcher and round, one after another on its own copy: a round
  // waits for its slowest searcher, and over several searches their times even out.
  constexpr std::size_t kPerRound = 4;
  std::vector<Proposal> props(n * kPerRound);
  std::vector<std::uint8_t> taken(robots, 0);
  std::atomic<bool> done{false};
  std::barrier sync(static_cast<std::ptrdiff_t>(n));
  // No exception may cross a barrier, or the others would wait there for ever: a searcher's
  // is kept and thrown by the first between rounds, after the helpers have been let go.
  std::vector<std::exception_ptr> errors(n);
  std::size_t used = 0;  // proposals this round
  const auto work = [&](std::size_t j) {
    for (std::size_t q = j; q < used; q += n) {
      Proposal& p = props[q];
      if (p.group.empty()) continue;
      try {
        p.gain = w[j]->replan(p.group, &p.old, p.choice.shorter_only, true, w[j]->expansions_for(p.choice));
        p.expanded = w[j]->last_expanded();
      } catch (...) {
        errors[j] = std::current_exception();
        return;
      }
    }
  };
  const auto release = [&] {  // the helpers wait at the start of a round: let them return
    done.store(true);
    sync.arrive_and_wait();
  };
  std::vector<std::jthread> helpers;
  try {
    for (std::size_t j = 1; j < n; ++j) {
      helpers.emplace_back([&, j] {
        for (;;) {
          sync.arrive_and_wait();  // a round begins, or the phase ends
          if (done.load()) return;
          work(j);
          sync.arrive_and_wait();
        }
      });
    }
  } catch (...) {  // no thread for some: arrive for them, so the others can be let go
    for (std::size_t k = helpers.size() + 1; k < n; ++k) sync.arrive_and_drop();
    release();
    throw;
  }
  try {
    while (!limits.reached(report)) {
      used = props.size();
      if (limits.options.iterations > 0) used = std::min(used, limits.options.iterations - report.iterations);
      for (std::size_t q = 0; q < used; ++q) {
        props[q].group = w[0]->choose(props[q].choice, &taken);
        props[q].gain = 0;
        props[q].kept = false;
      }
      for (std::size_t q = 0; q < used; ++q) {
        for (std::int32_t r : props[q].group) taken[static_cast<std::size_t>(r)] = 0;
      }
      sync.arrive_and_wait();
      work(0);
      sync.arrive_and_wait();
      for (const std::exception_ptr& e : errors) {
        if (e) std::rethrow_exception(e);
      }
      commit_round(w, props, used, t0, report);
    }
  } catch (...) {
    release();
    throw;
  }
  release();
}

}  // namespace

ImproveReport improve_plan(const RoutingGraph& graph, const Instance& inst,
                           std::vector<std::vector<Cell>>& paths, const ImproveOptions& options,
                           const Termination* stop, const std::vector<std::vector<Cell>>* first_half) {
  const Clock::time_point t0 = Clock::now();
  ImproveReport report;
  const MoveTable moves(graph);
  const std::int32_t horizon = search_horizon(stop);
  const Limits limits{options, stop, options.time_s > 0,
                      t0 + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(std::max(0.0, options.time_s)))};
  const std::size_t threads = std::clamp<std::size_t>(options.threads, 1, 64);
  // The replanning's distance tables go on to the searchers (random-1, N = 1000: 1,000 tables
  // each would otherwise make again).
  GoalDistances dist(moves, moves.ids(inst.goals));
  dist.set_memory_bound(kDistanceBytes / threads);
  std::int64_t given = -1;  // the flowtime of the plan given, when the replanning replaced it
  if (first_half != nullptr && options.replan_first_half && options.variant == Variant::kStay) {
    improve_detail::ReplanLimits rl;
    rl.horizon = horizon;
    rl.max_expansions = improve_detail::default_max_expansions(static_cast<std::size_t>(moves.size()));
    rl.widen_after = options.replan_widen_after;
    rl.time_up = [&] {
      return (stop != nullptr && stop->time_up()) || (limits.timed && Clock::now() >= limits.until);
    };
    if (limits.timed) rl.max_ms = options.replan_share * 1000 * options.time_s;
    if (rl.max_ms > 0 && replan_guess_ms(inst.size(), moves.size()) > 4 * rl.max_ms) {
      report.replan.used = report.replan.cut_short = true;  // far past its share: not begun
    } else {
      given = improve_detail::replan_from_first_half(graph, moves, inst, *first_half, paths, dist, rl,
                                                     report.replan)
                  .value_or(-1);
    }
  }
  std::vector<std::unique_ptr<Lns>> lns;
  for (std::size_t j = 0; j < threads; ++j) {
    // The first searcher draws from the seed itself: one thread gives the plans it always did.
    const std::uint64_t seed = options.seed + j * 0x9E3779B97F4A7C15ULL;
    // The others get copies (23 MB on warehouse-10-20-10-2-1 at N = 1000, copied faster than
    // made again); the last takes the tables themselves.
    lns.push_back(std::make_unique<Lns>(graph.grid(), moves, options, horizon, seed,
                                        j + 1 < threads ? GoalDistances(dist) : std::move(dist)));
    if (!lns.back()->load(paths, inst, stop)) {
      report.cut_short = stop != nullptr && stop->time_up();
      report.ms = since(t0);
      return report;
    }
  }
  report.flowtime_before = report.flowtime_after = lns[0]->flowtime();
  report.trace.emplace_back(since(t0), report.flowtime_before);
  if (given >= 0) {  // the profile starts from the plan given, the replanned one after it
    report.flowtime_before = given;
    report.trace.insert(report.trace.begin(), {0.0, given});
  }
  if (threads == 1) {
    run_serial(*lns[0], limits, t0, report);
  } else {
    run_rounds(lns, inst.size(), limits, t0, report);
  }
  report.flowtime_after = lns[0]->flowtime();
  if (report.accepted > 0) paths = lns[0]->paths();  // else `paths` holds the replanned plan, if any
  report.ms = since(t0);
  report.trace.emplace_back(report.ms, report.flowtime_after);
  return report;
}

}  // namespace tracs
