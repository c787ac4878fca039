#include "tracs/planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>

#include "lacam_store.hpp"
#include "planner_parts.hpp"
#include "planner_staging.hpp"
#include "tracs/peak_memory.hpp"
#include "tracs/prioritized_planning.hpp"
#include "tracs/unfinished_repair.hpp"
#include "tracs/validator.hpp"

namespace tracs {

// plan_metrics.cpp; stops the distance searches once `stop`'s deadline has passed.
void fill_metrics(const Grid& grid, const Instance& inst, PlanResult& res, const Termination& stop,
                  bool with_distances);

namespace {

using Clock = std::chrono::steady_clock;
using plan_detail::ms_since;
using plan_detail::read_finish;

LacamOptions search_options(const PlanOptions& options) {
  LacamOptions lo = options.lacam;
  lo.variant = options.variant;
  return lo;
}

// The search on the whole problem, from the starts: when it has seen every configuration
// reachable from where a scheduler run stopped, another run would most likely stop in an
// equally closed space; this search either solves the instance or proves it has no plan.
// True when it did one of those (`out` then holds the result); `report` says how it went.
bool search_from_start(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                       const LacamOptions& lo, const Termination& stop, ScheduleResult& out,
                       FinishReport& report) {
  const Clock::time_point t0 = Clock::now();
  LacamResult r = lacam_solve_in(store, graph, inst.starts, inst.goals, lo, stop);
  report.used = true;
  report.status = r.status;
  report.stats = r.stats;
  report.unfinished = inst.size();
  report.ms = ms_since(t0);
  if (r.status == PlanStatus::kNoRoute) {
    out.status = PlanStatus::kNoRoute;
    out.message = fmt::format(
        "no_route: no plan exists; the configuration search from the start "
        "saw all {} configurations reachable along the allowed moves",
        r.stats.nodes);
    return true;
  }
  if (r.status != PlanStatus::kSolved) return false;
  out = ScheduleResult{};
  out.solution.variant = lo.variant;
  out.solution.paths = std::move(r.paths);
  read_finish(inst, lo.variant, out.solution.paths, out.finish);
  report.steps = static_cast<std::int64_t>(out.solution.paths.empty() ? 0 : out.solution.paths[0].size()) - 1;
  return true;
}

// After every attempt ended unsolved: the search from the starts with the time that is left,
// bounded by memory rather than by nodes (stress seed 154, 12x11, 14 robots: no attempt solves
// it, this search does after 196,948 nodes, 0.41 s). On a large fleet the memory bound stops
// it within seconds (warehouse-10-20-10-2-1, N=1000: about 41,000 nodes per 512 MB of
// PlanOptions::last_search_memory_mb, about 5 s).
// Under the automatic step limit it runs without one: its first plans are long (10,344 steps
// on that 12x11 map), and a plan is never longer than the configurations the memory bound
// lets it keep. A step limit the caller set holds.
void search_last(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                 const PlanOptions& options, const Termination& stop, ScheduleResult& best,
                 FinishReport& report) {
  LacamOptions lo = search_options(options);
  lo.max_nodes = std::numeric_limits<std::size_t>::max();
  lo.max_memory_mb = options.last_search_memory_mb;
  const Termination bound = options.max_steps > 0 ? stop : stop.without_step_limit();
  if (search_from_start(store, graph, inst, lo, bound, best, report)) return;
  best.message += fmt::format("; the configuration search from the start ended {} after {} nodes",
                              to_string(report.status), report.stats.nodes);
  if (report.status == PlanStatus::kTimeLimit) best.status = PlanStatus::kTimeLimit;
}

// LaCAM from the configuration at the end of `sched`'s paths with `lo`, bounded by `bound`
// (the run's `stop` or a share of its time left); `what` names it in the message. On success
// the run is solved and the finish steps are read off the joined paths (stay: the last
// arrival; vanish: the step on the goal). A search that used up its share gave up
// (no_progress): the attempts after it have the rest.
void search_on(lacam::Store& store, const RoutingGraph& graph, const Instance& inst, const LacamOptions& lo,
               const Termination& stop, const Termination& bound, const char* what, ScheduleResult& sched,
               FinishReport& report) {
  report = finish_with_lacam_in(store, graph, inst.goals, sched.solution.paths, lo, bound);
  const bool out_of_share = report.status == PlanStatus::kTimeLimit && !stop.time_up();
  if (out_of_share) report.status = PlanStatus::kNoProgress;
  if (!report.used) return;
  // A failed search still leaves a longer valid prefix: finish steps from the joined paths.
  const std::size_t left = read_finish(inst, lo.variant, sched.solution.paths, sched.finish);
  if (report.status == PlanStatus::kSolved) {
    sched.status = PlanStatus::kSolved;
    sched.message.clear();
    return;
  }
  sched.message += fmt::format(
      "; {} from step {} ({} robots unfinished) ran "
      "{} stages, {} nodes, and ended {}{} with {} robots unfinished",
      what, report.from_step, report.unfinished, report.stages, report.stats.nodes, to_string(report.status),
      out_of_share ? " at its share of the time left" : "", left);
  if (report.status == PlanStatus::kTimeLimit) sched.status = PlanStatus::kTimeLimit;
}

// The finishing search of an attempt, from where the scheduler (or safe parking) stopped, with
// `share` of the time left.
void finish_by_search(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                      const PlanOptions& options, const Termination& stop, ScheduleResult& sched,
                      FinishReport& report, double share = 1) {
  search_on(store, graph, inst, search_options(options), stop, stop.share_of_left(share),
            "the configuration search", sched, report);
}

// The attempts of a stay run, in order. The scheduler re-runs with one setting changed: its
// stuck states differ, and the search finishes different ones (warehouse-10-20-10-2-1, N=500,
// random-1..25: each setting alone ends 16-18 runs solved, the four in this order 24).
// Staging through holding cells comes second: where the map has open areas it solves what the
// others do not (N=1000 there: 25 of 25, the others none), in well under a second, while a
// scheduler re-run at that density can take most of a minute (81x125 preset, N=1111, seed 2:
// 50 s with lookahead 4). In a dense fleet it comes first (StagingOptions::first_density).
// Prioritized planning comes next, before the re-runs, with half of the time left: in stress
// seeds 1-1,000 it takes the runs to 997 solved (972 in session 14), and of the 6 it takes
// from the re-runs and safe parking, every plan is shorter (flowtime 37,947 against 395,969 in
// all). Safe parking from the start, then the search, is the last (18 of the 25 at N=500
// alone).
enum class Attempt {
  kScheduler,
  kStaging,
  kPrioritized,
  kLookahead,
  kNoGoalAvoidance,
  kParkPenalty,
  kParking
};
constexpr std::array<Attempt, 7> kAttemptOrder = {
    Attempt::kScheduler,       Attempt::kStaging,     Attempt::kPrioritized, Attempt::kLookahead,
    Attempt::kNoGoalAvoidance, Attempt::kParkPenalty, Attempt::kParking};
constexpr int kAttemptKinds = static_cast<int>(kAttemptOrder.size());

// The options of an attempt, or nothing when it would repeat an earlier one exactly (its
// change is already in `base`) or is switched off.
std::optional<PlanOptions> attempt_options(const PlanOptions& base, Attempt kind) {
  PlanOptions o = base;
  switch (kind) {
    case Attempt::kStaging:
      if (!base.stage) return std::nullopt;
      break;
    case Attempt::kPrioritized:
      if (!base.prioritize) return std::nullopt;
      break;
    case Attempt::kLookahead:
      if (base.scheduler.lookahead == 4) return std::nullopt;
      o.scheduler.lookahead = 4;
      break;
    case Attempt::kNoGoalAvoidance:
      if (!base.avoid_goals) return std::nullopt;
      o.avoid_goals = false;
      break;
    case Attempt::kParkPenalty:
      if (base.scheduler.park_penalty == 8) return std::nullopt;
      o.scheduler.park_penalty = 8;
      break;
    default:
      break;
  }
  return o;
}

std::ptrdiff_t count_unfinished(const ScheduleResult& r) {
  return std::count(r.finish.begin(), r.finish.end(), -1);
}

// One run of safe parking from the start; what it leaves unfinished goes to the search.
ScheduleResult park_once(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                         const PlanOptions& options, const ParkingOptions& po, const Termination& stop,
                         ParkingReport& parking, FinishReport& report) {
  ScheduleResult sched;
  sched.solution.variant = options.variant;
  parking = park_with_pibt(graph, inst.starts, inst.goals, po, stop, sched.solution.paths);
  sched.status = parking.status;
  if (!parking.used) {
    sched.finish.assign(inst.size(), -1);
    sched.message = fmt::format("no_progress: safe parking skipped, its distance tables would pass {} MB",
                                po.max_memory_mb);
    return sched;
  }
  read_finish(inst, options.variant, sched.solution.paths, sched.finish);
  if (parking.status == PlanStatus::kSolved) return sched;
  sched.message =
      fmt::format("{}: safe parking released {} of {} robots in {} steps ({})", to_string(parking.status),
                  parking.parked, inst.size(), parking.steps, parking.stall);
  if (parking.status == PlanStatus::kNoProgress && options.finish_with_search) {
    finish_by_search(store, graph, inst, options, stop, sched, report);
  }
  return sched;
}

// Up to options.parking_tries runs with seeds seed, seed + 1, ...: the few robots one run
// leaves depend on PIBT's tie-breaks, and another run often leaves a set the search finishes
// (81x125 preset, N=600, seed 3: five of eight seeds solved).
ScheduleResult park_and_finish(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                               const PlanOptions& options, const Termination& stop, ParkingReport& parking,
                               FinishReport& report) {
  ScheduleResult best;
  const int tries = std::max(1, options.parking_tries);
  for (int k = 0; k < tries; ++k) {
    if (k > 0 && stop.time_up()) break;
    ParkingOptions po = options.parking;
    po.seed += static_cast<std::uint64_t>(k);
    ParkingReport pr;
    FinishReport fr;
    ScheduleResult sched = park_once(store, graph, inst, options, po, stop, pr, fr);
    if (k == 0 || sched.status == PlanStatus::kSolved || count_unfinished(sched) < count_unfinished(best)) {
      best = std::move(sched);
      parking = pr;
      report = fr;
    }
    parking.tries = k + 1;
    if (best.status != PlanStatus::kNoProgress || !pr.used) break;  // solved, a limit, or skipped
  }
  return best;
}

// The prioritized-planning attempt: its plan, or every robot at its start and the reason.
ScheduleResult prioritize(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options,
                          const Termination& stop, PrioritizedReport& report) {
  ScheduleResult sched;
  sched.solution.variant = options.variant;
  report = plan_prioritized(graph, inst, options.prioritized, stop, sched.solution.paths);
  sched.status = report.status;
  read_finish(inst, options.variant, sched.solution.paths, sched.finish);
  if (report.status == PlanStatus::kSolved) return sched;
  sched.message =
      fmt::format("{}: prioritized planning placed at most {} of {} robots in {} orders ({} states)",
                  to_string(report.status), report.most_planned, inst.size(), report.orders, report.expanded);
  if (report.last_failed >= 0) {
    const auto r = static_cast<std::size_t>(report.last_failed);
    sched.message +=
        fmt::format("; the last search that failed: robot {} from {} to {}", r,
                    cell_text(graph.grid(), inst.starts[r]), cell_text(graph.grid(), inst.goals[r]));
  }
  return sched;
}

// Robots per free cell of the map.
double robots_per_free_cell(const Grid& grid, const Instance& inst) {
  return static_cast<double>(inst.size()) / static_cast<double>(std::max<std::size_t>(1, grid.free_count()));
}

// `skip_search(unfinished)` true: the run is left unfinished for a later attempt to take over.
ScheduleResult schedule_and_finish(lacam::Store& store, const RoutingGraph& graph, const Instance& inst,
                                   const PlanOptions& options, const Termination& stop,
                                   std::vector<std::vector<Cell>> routes, FinishReport& report,
                                   RepairReport& repair, const std::function<bool(std::size_t)>& skip_search,
                                   double search_share) {
  SchedulerOptions so = options.scheduler;
  so.variant = options.variant;
  so.rho = options.rho;
  so.headway = options.headway;
  if (options.finish_with_search && options.handover_steps > 0 && so.livelock_steps == 0) {
    so.livelock_steps = options.handover_steps;
  }
  ScheduleResult sched = EdgeScheduler(graph, so).run(inst, std::move(routes), stop);
  // A few robots short: planned again around the others first, which takes milliseconds where
  // the configuration search can take seconds (unfinished_repair.hpp). `--finisher none` keeps
  // the scheduler alone.
  if (sched.status == PlanStatus::kNoProgress && options.variant == Variant::kStay &&
      options.finish_with_search &&
      static_cast<std::size_t>(count_unfinished(sched)) <= options.repair.up_to &&
      robots_per_free_cell(graph.grid(), inst) <= options.repair.max_density &&
      repair_unfinished(graph, inst, options.repair, stop, sched, repair)) {
    return sched;
  }
  if (sched.status == PlanStatus::kNoProgress && options.finish_with_search &&
      !(skip_search && skip_search(static_cast<std::size_t>(count_unfinished(sched))))) {
    finish_by_search(store, graph, inst, options, stop, sched, report, search_share);
  }
  return sched;
}

// Other robots' goals a robot is expected to pass (StagingOptions::first_crossings): the robots
// per free cell times the mean Manhattan distance between start and goal.
double goals_on_the_way(const Grid& grid, const Instance& inst, double density) {
  if (inst.size() == 0) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < inst.size(); ++i) sum += grid.manhattan(inst.starts[i], inst.goals[i]);
  return density * sum / static_cast<double>(inst.size());
}

// A threshold of 0 is off.
bool dense_enough(double threshold, double value) { return threshold > 0 && value >= threshold; }

// The share of the free cells that lie in one-cell corridors: blocked (or off the map) on both
// sides across one axis. A robot parked on such a cell walls the corridor in.
double one_cell_corridor_share(const Grid& grid) {
  if (grid.free_count() == 0) return 0;
  std::size_t narrow = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.is_free(Point{x, y})) continue;
      const bool walled_across_x = !grid.is_free(Point{x - 1, y}) && !grid.is_free(Point{x + 1, y});
      const bool walled_across_y = !grid.is_free(Point{x, y - 1}) && !grid.is_free(Point{x, y + 1});
      narrow += walled_across_x || walled_across_y;
    }
  }
  return static_cast<double>(narrow) / static_cast<double>(grid.free_count());
}

// The direct routes of a solve(), made when a scheduler run first needs them: the hybrid
// router's, and for stay the same moved off goals parked before they pass.
struct DirectRoutes {
  bool made = false;
  std::vector<std::vector<Cell>> raw, refined;
};

// When staging runs, and its holding cells and their assignment (made when first needed, so
// that a run the first attempt solves never makes them).
class StagingChoice {
 public:
  StagingChoice(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options,
                const Termination& stop, int attempts)
      : graph_(graph), inst_(inst), options_(options), stop_(stop), attempts_(attempts) {}

  struct Holding {
    std::vector<Cell> cells, assigned;
    bool regular = false;  // the period lattice alone has a cell for every robot
  };
  const Holding& holding() {
    if (!holding_) {
      const StagingOptions& so = options_.staging;
      Holding h;
      h.cells = holding_cells(graph_, so.period);
      h.regular = h.cells.size() >= inst_.size();
      if (!h.regular && so.wide_period > so.period) {
        std::vector<Cell> wide = holding_cells(graph_, so.period, so.wide_period);
        if (wide.size() > h.cells.size()) h.cells = std::move(wide);
      }
      h.assigned = assign_holding(graph_, h.cells, inst_, stop_, so.hold_in_place);
      holding_ = std::move(h);
    }
    return *holding_;
  }
  // Staging can plan every robot: it is on, an attempt, and has a cell for each.
  bool fits() { return stay() && attempts_ > 1 && options_.stage && !holding().assigned.empty(); }
  // Staging on the regular lattice alone, or beyond it in a big fleet
  // (StagingOptions::first_beyond_lattice_from).
  bool lattice_fits() {
    const std::size_t beyond_from = options_.staging.first_beyond_lattice_from;
    return fits() && (holding().regular || (beyond_from > 0 && inst_.size() >= beyond_from));
  }
  // Staging goes first in a dense fleet, or where robots pass many goals on their way; the
  // latter figure goes to the report.
  bool first(StagingReport& report) {
    const double density = robots_per_free_cell(graph_.grid(), inst_);
    report.goals_on_the_way = stay() ? goals_on_the_way(graph_.grid(), inst_, density) : 0;
    const StagingOptions& so = options_.staging;
    const bool by_density = dense_enough(so.first_density, density);
    const bool by_crossings =
        inst_.size() >= so.first_crossings_from && dense_enough(so.first_crossings, report.goals_on_the_way);
    compare_ = by_density && !by_crossings && so.compare_below > 0 &&
               one_cell_corridor_share(graph_.grid()) < so.compare_below;
    return (by_density || by_crossings) && lattice_fits();
  }
  // A staged plan that went first gets the first scheduler run after it, for a second plan
  // (StagingOptions::compare_below); set by first().
  bool compare() const { return compare_; }

 private:
  bool stay() const { return options_.variant == Variant::kStay; }

  const RoutingGraph& graph_;
  const Instance& inst_;
  const PlanOptions& options_;
  const Termination& stop_;
  int attempts_;
  std::optional<Holding> holding_;
  bool compare_ = false;
};

// What one attempt's run needs besides its kind and options.
struct AttemptContext {
  lacam::Store& store;
  const RoutingGraph& graph;
  const Instance& inst;
  const PlanOptions& options;  // the run's, not the attempt's
  const Termination& stop;
  Clock::time_point clock_start;
  DirectRoutes& routes;
  StagingChoice& staging;
  PlanResult& res;
  std::vector<std::vector<Cell>>& first_half;
};

// A scheduler run on the direct routes with its repair and finishing search (skipped when
// `skip_search` says so for the robots it left), the search getting `search_share` of the
// time left.
ScheduleResult run_scheduler(AttemptContext& c, const PlanOptions& a,
                             const std::function<bool(std::size_t)>& skip_search, double search_share,
                             FinishReport& report, RepairReport& repair) {
  const bool stay = c.options.variant == Variant::kStay;
  return schedule_and_finish(c.store, c.graph, c.inst, a, c.stop,
                             a.avoid_goals && stay ? c.routes.refined : c.routes.raw, report, repair,
                             skip_search, search_share);
}

// One attempt of `kind` with its options `a`; the k-th of `attempts`.
ScheduleResult run_attempt(AttemptContext& c, Attempt kind, const PlanOptions& a, int k, int attempts,
                           FinishReport& report, RepairReport& repair) {
  PlanMetrics& m = c.res.metrics;
  switch (kind) {
    case Attempt::kParking:
      return park_and_finish(c.store, c.graph, c.inst, a, c.stop, m.parking, report);
    case Attempt::kPrioritized:
      return prioritize(c.graph, c.inst, a, c.stop, m.prioritized);
    case Attempt::kStaging: {
      // Its first half is kept for a replanning after it: the improvement phase's, or the polish's.
      const bool replan = c.options.improve ? c.options.improvement.replan_first_half
                                            : polish_replans(c.options.polish, c.graph.grid(), c.inst.size());
      return stage_and_plan(c.graph, c.inst, c.staging.holding().cells, c.staging.holding().assigned, a,
                            c.clock_start, c.stop, m.staging, replan ? &c.first_half : nullptr);
    }
    default:
      break;
  }
  // The first scheduler run hands a heavily unfinished end to staging, the next attempt,
  // instead of a finishing search that would fail (StagingOptions::search_unfinished).
  const std::size_t hand_over_above = c.options.staging.search_unfinished;
  const std::function<bool(std::size_t)> staging_takes_over = [&](std::size_t unfinished) {
    if (hand_over_above == 0 || unfinished <= hand_over_above || !c.staging.lattice_fits()) return false;
    m.staging.took_over_from = unfinished;
    return true;
  };
  return run_scheduler(c, a, k == 0 ? staging_takes_over : std::function<bool(std::size_t)>{},
                       k + 1 < attempts ? c.options.search_time_share : 1.0, report, repair);
}

std::int64_t flowtime_of(const std::vector<std::int64_t>& finish) {
  return std::accumulate(finish.begin(), finish.end(), std::int64_t{0});
}

// A second plan for a staged one that went first on a map of wider aisles
// (StagingOptions::compare_below): the first scheduler run's, with its reports.
struct SecondPlan {
  ScheduleResult sched;
  FinishReport finisher;
  RepairReport repair;
};

// The first scheduler run after the staged plan, within half the time left and without a
// finishing search when it leaves more robots than staging would take over from; nothing when
// it does not solve.
std::optional<SecondPlan> schedule_for_comparison(AttemptContext& c, const std::function<bool()>& route) {
  StagingReport& st = c.res.metrics.staging;
  if (c.stop.time_up()) return std::nullopt;
  const Termination bound = c.stop.share_of_left(0.5);
  st.compared = true;
  if (!route() || bound.time_up()) return std::nullopt;
  AttemptContext bounded{c.store,       c.graph,  c.inst,    c.options, bound,
                         c.clock_start, c.routes, c.staging, c.res,     c.first_half};
  const std::size_t search_up_to = c.options.staging.search_unfinished;
  SecondPlan second;
  second.sched = run_scheduler(
      bounded, c.options,
      [&](std::size_t unfinished) { return search_up_to > 0 && unfinished > search_up_to; },
      c.options.search_time_share, second.finisher, second.repair);
  second.finisher.attempt = c.res.metrics.attempts++;
  if (second.sched.status != PlanStatus::kSolved) return std::nullopt;
  return second;
}

// The best attempt's finishing search gave up: it goes on from the longer prefix it left, with
// the time left, bounded by the finishing searches' memory bound instead of their node count
// (PlanOptions::continue_search).
void continue_finishing(AttemptContext& c, ScheduleResult& best) {
  LacamOptions lo = search_options(c.options);
  lo.max_nodes = std::numeric_limits<std::size_t>::max();
  search_on(c.store, c.graph, c.inst, lo, c.stop, c.stop, "the finishing search gone on past its node bound",
            best, c.res.metrics.continued_search);
}

// After the attempts, when none solved: the search from the starts, then the best attempt's
// finishing search gone on; and the status when the time ran out. The best attempt may have
// stopped for want of progress, but the run stopped because the time ran out (in a later
// attempt, or before the rest could run): the status says so, and the best partial plan stays.
void end_attempts(AttemptContext& c, bool out_of_time, ScheduleResult& best) {
  const bool searches = c.options.finish_with_search;
  // (After a search from the starts that ended on its node bound, too.)
  if (searches && best.status == PlanStatus::kNoProgress && c.options.last_search) {
    if (c.stop.time_up()) {
      out_of_time = true;
    } else {
      search_last(c.store, c.graph, c.inst, c.options, c.stop, best, c.res.metrics.last_search);
    }
  }
  // Second: where the search from the starts solves, its plans are shorter (roughened stress
  // seeds 574, 1978: makespans 116 and 142 against 365 and 241).
  const FinishReport& finisher = c.res.metrics.finisher;
  if (searches && best.status == PlanStatus::kNoProgress && c.options.continue_search && finisher.used &&
      finisher.status == PlanStatus::kNoProgress) {
    if (c.stop.time_up()) {
      out_of_time = true;
    } else {
      continue_finishing(c, best);
    }
  }
  if (out_of_time && best.status == PlanStatus::kNoProgress) {
    best.status = PlanStatus::kTimeLimit;
    best.message = fmt::format("time_limit: {} s passed during the attempts; the best of them ended {}",
                               c.options.time_limit_s, best.message);
  }
}

// Everything solve() does between the routes and the metrics: the attempts in order, then
// the last search. `res` gets the reports; the best result comes back.
// A staged plan's first half goes to `first_half` when the improvement phase will replan from it;
// the scheduler's plan to compare with a staged one to `second`.
ScheduleResult run_attempts(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options,
                            const Termination& stop, Clock::time_point clock_start,
                            const std::function<bool()>& route, DirectRoutes& routes, PlanResult& res,
                            std::vector<std::vector<Cell>>& first_half, std::optional<SecondPlan>& second) {
  const bool stay = options.variant == Variant::kStay;
  const int attempts =
      stay && options.finish_with_search ? std::clamp(options.attempts, 1, kAttemptKinds) : 1;
  StagingChoice staging(graph, inst, options, stop, attempts);
  const bool stage_first = staging.first(res.metrics.staging);
  std::array<Attempt, kAttemptOrder.size()> order = kAttemptOrder;
  if (stage_first) std::swap(order[0], order[1]);
  lacam::Store store;  // every search of this solve() reuses its blocks
  AttemptContext context{store, graph, inst, options, stop, clock_start, routes, staging, res, first_half};
  ScheduleResult best;
  bool out_of_time = false;  // attempts (or the last search) left untried at the deadline
  for (int k = 0; k < attempts; ++k) {
    if (k > 0 && stop.time_up()) {
      out_of_time = true;
      break;
    }
    // Beyond the lattice, prioritized planning before staging: on small layouts its plans are
    // shorter (stress seeds 1-2,000: staged before it, 25 of 1,011 stay runs longer, median
    // 2.6x). Decided here, when the second attempt is due, so that a run the first attempt
    // solves never makes the holding cells.
    if (k == 1 && !stage_first && staging.fits() && !staging.lattice_fits()) std::swap(order[1], order[2]);
    const Attempt kind = order[static_cast<std::size_t>(k)];
    const std::optional<PlanOptions> changed = attempt_options(options, kind);
    if (!changed) continue;
    const bool routed_attempt =
        kind != Attempt::kParking && kind != Attempt::kStaging && kind != Attempt::kPrioritized;
    if (routed_attempt && !route()) {
      best.status = PlanStatus::kTimeLimit;
      best.message = res.message;
      break;
    }
    FinishReport report;
    RepairReport repair;
    ScheduleResult sched = run_attempt(context, kind, *changed, k, attempts, report, repair);
    report.attempt = k;
    ++res.metrics.attempts;
    out_of_time |= sched.status == PlanStatus::kTimeLimit;  // kept below or not
    if (k == 0 || sched.status == PlanStatus::kSolved || count_unfinished(sched) < count_unfinished(best)) {
      best = std::move(sched);
      res.metrics.finisher = report;
      res.metrics.repair = repair;
    }
    if (best.status != PlanStatus::kNoProgress) break;  // solved, or a limit that ends every try
    if (report.used && report.status == PlanStatus::kNoRoute) {
      search_from_start(store, graph, inst, search_options(options), stop, best, res.metrics.last_search);
      break;
    }
  }
  if (stage_first && staging.compare() && best.status == PlanStatus::kSolved && res.metrics.attempts == 1) {
    second = schedule_for_comparison(context, route);
  }
  end_attempts(context, out_of_time, best);
  return best;
}

// The passes on a solved plan, in order: the reordering, the improvement phase (or else the
// polish of a long plan) and the tail shortening, each when its option is on; under `vanish`
// the improvement phase alone. (The polish of `vanish` plans cost more than it gained:
// examples/layouts/maze-33-33-1 at 40%, seed 1, 299,386 -> 277,532 in 2 s instead of 0.1 s.)
void run_passes(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options,
                const Termination& stop, Clock::time_point clock_start,
                const std::vector<std::vector<Cell>>& first_half, PlanResult& res) {
  const bool stay = options.variant == Variant::kStay;
  if (options.reorder && stay) {
    const Clock::time_point r0 = Clock::now();
    res.metrics.reorder = reorder_plan(res.solution.paths, options.reordering, &stop);
    res.metrics.reorder.used = true;
    if (res.metrics.reorder.improved) read_finish(inst, Variant::kStay, res.solution.paths, res.finish);
    res.metrics.reorder.ms = ms_since(r0);
  }
  // The passes on a solved plan stop at nine tenths of the time limit: the metrics and the
  // self-check after them keep polling the deadline, and a plan that is solved must not end as
  // time_limit there.
  const Termination polish_stop(options.time_limit_s > 0 ? 0.9 * options.time_limit_s : options.time_limit_s,
                                stop.max_steps(), clock_start);
  ImproveOptions improvement = options.improvement;
  improvement.variant = options.variant;
  if (options.improve) {
    res.metrics.improve = improve_plan(graph, inst, res.solution.paths, improvement, &polish_stop,
                                       first_half.empty() ? nullptr : &first_half);
    res.metrics.improve.used = true;
    if (res.metrics.improve.accepted > 0 || res.metrics.improve.replan.kept) {
      read_finish(inst, options.variant, res.solution.paths, res.finish);
    }
  }
  if (!options.improve && stay) {
    res.metrics.polish = polish_plan(graph, inst, res.solution.paths, res.finish, options.polish, improvement,
                                     &polish_stop, first_half.empty() ? nullptr : &first_half);
    if (res.metrics.polish.accepted > 0 || res.metrics.polish.replan.kept) {
      read_finish(inst, options.variant, res.solution.paths, res.finish);
    }
  }
  // Last, so that it only shortens what the improvement phase leaves (which is the same as
  // without it): that phase's random path would lead elsewhere from another start.
  if (options.tail.enabled && stay) {
    res.metrics.tail = shorten_tail(graph, inst, res.solution.paths, options.tail, &polish_stop);
    if (res.metrics.tail.used && res.metrics.tail.flowtime_after < res.metrics.tail.flowtime_before) {
      read_finish(inst, Variant::kStay, res.solution.paths, res.finish);
    }
  }
}

// The scheduler's plan, solution and reports, in place of the staged one in `res`.
void adopt(const SecondPlan& second, Solution solution, std::vector<std::int64_t> finish, PlanResult& res) {
  res.metrics.staging.replaced = true;
  res.solution = std::move(solution);
  res.finish = std::move(finish);
  res.metrics.scheduler = second.sched.stats;
  res.metrics.finisher = second.finisher;
  res.metrics.repair = second.repair;
}

// The scheduler's plan gets the passes the staged one had (the polish, the tail shortening),
// and replaces it in `res` when its flowtime is then lower: the polish, replanning a staged
// plan from its first half, can make the staged one the shorter (a 70x26 warehouse of
// two-cell aisles at 10% of the free cells).
void compare_after_passes(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options,
                          const Termination& stop, Clock::time_point clock_start, SecondPlan second,
                          PlanResult& res) {
  PlanResult other;
  other.solution = std::move(second.sched.solution);
  other.finish = std::move(second.sched.finish);
  run_passes(graph, inst, options, stop, clock_start, {}, other);
  StagingReport& st = res.metrics.staging;
  st.compared_flowtime = flowtime_of(other.finish);
  if (st.compared_flowtime >= flowtime_of(res.finish)) return;
  adopt(second, std::move(other.solution), std::move(other.finish), res);
  res.metrics.reorder = other.metrics.reorder;
  res.metrics.polish = other.metrics.polish;
  res.metrics.tail = other.metrics.tail;
}

// Under --improve: the scheduler's plan, when its flowtime is lower, goes to the improvement
// phase in place of the staged one, together with the staged plan's first half. The phase
// replans from that first half first and keeps the shorter of the two (a robot the replanning
// cannot place takes its path in the plan given, as it would the staged one), so its search
// starts from the shortest of the three. Compared after the phase instead, each would need
// the phase's time.
void give_shorter_to_improvement(SecondPlan second, PlanResult& res) {
  StagingReport& st = res.metrics.staging;
  st.compared_flowtime = flowtime_of(second.sched.finish);
  if (st.compared_flowtime >= flowtime_of(res.finish)) return;
  adopt(second, std::move(second.sched.solution), std::move(second.sched.finish), res);
}

}  // namespace

PlanResult solve(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options) {
  const Clock::time_point t0 = Clock::now();
  const Grid& grid = graph.grid();
  PlanResult res;
  res.solution.variant = options.variant;
  const std::int64_t max_steps =
      options.max_steps > 0 ? options.max_steps : 64LL * (grid.width() + grid.height()) + 1000;
  const Clock::time_point clock_start = options.clock_start.value_or(t0);
  const Termination stop(options.time_limit_s, max_steps, clock_start);
  auto time_up_in = [&](const char* phase) {
    if (!stop.time_up()) return false;
    res.status = PlanStatus::kTimeLimit;
    res.message = fmt::format("time_limit: {} s passed during {} ({:.0f} ms after the start)",
                              options.time_limit_s, phase, ms_since(clock_start));
    return true;
  };
  // Planning time ends with the complete plan (SPEC 2); the metrics and the self-check after it
  // are timed apart, as check_ms.
  std::optional<Clock::time_point> planned;
  auto finish = [&] {
    if (planned) {
      res.metrics.check_ms = ms_since(*planned);
    } else {
      res.metrics.planning_ms = ms_since(t0);
    }
    res.metrics.peak_rss_mb = peak_rss_mb();
    return res;
  };

  DirectRoutes routes;
  const auto route = [&]() -> bool {  // false: the deadline passed (res.message says where)
    if (routes.made) return true;
    routes.made = true;
    const Clock::time_point r0 = Clock::now();
    if (!time_up_in("routing")) {
      HybridRouter router(graph, options.router);
      routes.raw = router.route_all(inst.starts, inst.goals, &stop);
    }
    if (time_up_in("routing")) {
      std::size_t routed = 0;
      for (const auto& r : routes.raw) routed += !r.empty();
      res.message += fmt::format(", {} of {} robots routed", routed, inst.size());
      res.metrics.routing_ms = ms_since(r0);
      return false;
    }
    if (options.variant == Variant::kStay && options.avoid_goals) {
      routes.refined = routes.raw;
      res.metrics.goal_avoid = avoid_parked_goals(graph, inst, routes.refined, options.goal_avoid, &stop);
    }
    res.metrics.routing_ms = ms_since(r0);
    return !time_up_in("goal-aware route refinement");
  };

  const Clock::time_point t1 = Clock::now();
  std::vector<std::vector<Cell>> first_half;  // of a staged plan, for the improvement phase
  std::optional<SecondPlan> second;           // the scheduler's, to compare with a staged plan
  ScheduleResult best =
      run_attempts(graph, inst, options, stop, clock_start, route, routes, res, first_half, second);
  res.status = best.status;
  res.message = std::move(best.message);
  if (res.metrics.attempts > 1 && res.status != PlanStatus::kSolved) {
    res.message += fmt::format(" (best of {} attempts)", res.metrics.attempts);
  }
  if (res.metrics.attempts == 0) return finish();  // the deadline passed while routing
  res.solution = std::move(best.solution);
  res.finish = std::move(best.finish);
  res.metrics.scheduler = best.stats;
  res.metrics.scheduling_ms = ms_since(t1) - res.metrics.routing_ms;
  if (res.status == PlanStatus::kSolved) {
    if (second && options.improve) {
      give_shorter_to_improvement(std::move(*second), res);
      second.reset();
    }
    run_passes(graph, inst, options, stop, clock_start, first_half, res);
    if (second) compare_after_passes(graph, inst, options, stop, clock_start, std::move(*second), res);
  }
  for (const auto& r : routes.refined.empty() ? routes.raw : routes.refined) {
    if (!r.empty()) res.metrics.route_length += static_cast<std::int64_t>(r.size()) - 1;
  }
  // Staged first (and kept, where the scheduler's routes were made to compare with it).
  if (!routes.made || (res.metrics.staging.compared && !res.metrics.staging.replaced)) {
    res.metrics.route_length = res.metrics.staging.route_length;
  }
  planned = Clock::now();
  res.metrics.planning_ms = std::chrono::duration<double, std::milli>(*planned - t0).count();

  fill_metrics(grid, inst, res, stop, options.distance_metrics);
  if (res.status == PlanStatus::kSolved && options.validate) {
    if (time_up_in("the metrics, before validation")) return finish();
    const ValidationReport report = validate_solution(grid, inst, res.solution);
    res.metrics.validated = report.valid;
    if (!report.valid) {  // never expected: say so loudly rather than hand out a bad plan
      res.status = PlanStatus::kInvalidPlan;
      res.message = "internal error, the plan failed validation: " +
                    (report.violations.empty() ? std::string("?") : report.violations.front().describe());
    }
  }
  return finish();
}

PlanResult solve(const BuiltGraph& built, const Instance& inst, const PlanOptions& options) {
  PlanResult res = solve(built.graph, inst, options);
  res.metrics.graph_ms = built.report.build_ms;
  return res;
}

}  // namespace tracs
