#include "tracs/planner.hpp"

#include <fmt/format.h>

#include <chrono>

#include "tracs/validator.hpp"

namespace tracs {

void fill_metrics(const Grid& grid, const Instance& inst, PlanResult& res);  // plan_metrics.cpp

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
  const Termination stop(options.time_limit_s, max_steps, t0);

  HybridRouter router(graph, options.router);
  std::vector<std::vector<Cell>> routes = router.route_all(inst.starts, inst.goals);
  if (options.variant == Variant::kStay && options.avoid_goals) {
    res.metrics.goal_avoid = avoid_parked_goals(graph, inst, routes, options.goal_avoid);
  }
  for (const auto& r : routes) {
    if (!r.empty()) res.metrics.route_length += static_cast<std::int64_t>(r.size()) - 1;
  }
  res.metrics.routing_ms = ms_since(t0);

  const Clock::time_point t1 = Clock::now();
  SchedulerOptions so = options.scheduler;
  so.variant = options.variant;
  so.rho = options.rho;
  so.headway = options.headway;
  if (auto why = stop.check(0)) {
    res.status = *why;
    res.message = fmt::format("{} after routing ({:.0f} ms)", to_string(*why), res.metrics.routing_ms);
  } else {
    ScheduleResult sched = EdgeScheduler(graph, so).run(inst, std::move(routes), stop);
    res.status = sched.status;
    res.message = std::move(sched.message);
    res.solution = std::move(sched.solution);
    res.finish = std::move(sched.finish);
    res.metrics.scheduler = sched.stats;
  }
  res.metrics.scheduling_ms = ms_since(t1);
  res.metrics.planning_ms = ms_since(t0);

  fill_metrics(grid, inst, res);
  if (options.validate && res.status == PlanStatus::kSolved) {
    const ValidationReport report = validate_solution(grid, inst, res.solution);
    res.metrics.validated = report.valid;
    if (!report.valid) {  // never expected: say so loudly rather than hand out a bad plan
      res.status = PlanStatus::kInvalidPlan;
      res.message = "internal error, the plan failed validation: " +
                    (report.violations.empty() ? std::string("?") : report.violations.front().describe());
    }
  }
  return res;
}

PlanResult solve(const BuiltGraph& built, const Instance& inst, const PlanOptions& options) {
  PlanResult res = solve(built.graph, inst, options);
  res.metrics.graph_ms = built.report.build_ms;
  return res;
}

}  // namespace tracs
