#include "tracs/planner.hpp"

#include <fmt/format.h>

#include <chrono>

#include "tracs/peak_memory.hpp"
#include "tracs/validator.hpp"

namespace tracs {

// plan_metrics.cpp; stops the distance searches once `stop`'s deadline has passed.
void fill_metrics(const Grid& grid, const Instance& inst, PlanResult& res, const Termination& stop);

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

PlanResult solve(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options) {
  const Clock::time_point t0 = Clock::now();
  const Grid& grid = graph.grid();
  PlanResult res;
  res.solution.variant = options.variant;
  const std::int64_t max_steps = options.max_steps > 0
                                     ? options.max_steps
                                     : 64LL * (grid.width() + grid.height()) + 1000;
  const Clock::time_point clock_start = options.clock_start.value_or(t0);
  const Termination stop(options.time_limit_s, max_steps, clock_start);
  auto time_up_in = [&](const char* phase) {
    if (!stop.time_up()) return false;
    res.status = PlanStatus::kTimeLimit;
    res.message = fmt::format("time_limit: {} s passed during {} ({:.0f} ms after the start)",
                              options.time_limit_s, phase, ms_since(clock_start));
    return true;
  };
  auto finish = [&] {
    res.metrics.planning_ms = ms_since(t0);
    res.metrics.peak_rss_mb = peak_rss_mb();
    return res;
  };

  std::vector<std::vector<Cell>> routes;
  if (!time_up_in("routing")) {
    HybridRouter router(graph, options.router);
    routes = router.route_all(inst.starts, inst.goals, &stop);
  }
  if (time_up_in("routing")) {
    std::size_t routed = 0;
    for (const auto& r : routes) routed += !r.empty();
    res.message += fmt::format(", {} of {} robots routed", routed, inst.size());
    res.metrics.routing_ms = ms_since(t0);
    return finish();
  }
  if (options.variant == Variant::kStay && options.avoid_goals) {
    res.metrics.goal_avoid = avoid_parked_goals(graph, inst, routes, options.goal_avoid, &stop);
  }
  for (const auto& r : routes) {
    if (!r.empty()) res.metrics.route_length += static_cast<std::int64_t>(r.size()) - 1;
  }
  res.metrics.routing_ms = ms_since(t0);
  if (time_up_in("goal-aware route refinement")) return finish();

  const Clock::time_point t1 = Clock::now();
  SchedulerOptions so = options.scheduler;
  so.variant = options.variant;
  so.rho = options.rho;
  so.headway = options.headway;
  ScheduleResult sched = EdgeScheduler(graph, so).run(inst, std::move(routes), stop);
  res.status = sched.status;
  res.message = std::move(sched.message);
  res.solution = std::move(sched.solution);
  res.finish = std::move(sched.finish);
  res.metrics.scheduler = sched.stats;
  res.metrics.scheduling_ms = ms_since(t1);

  fill_metrics(grid, inst, res, stop);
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
