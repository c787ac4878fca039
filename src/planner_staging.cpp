// The staging attempt (planner_staging.hpp, staging.hpp).
#include "planner_staging.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "planner_parts.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/plan_compression.hpp"

namespace tracs {
namespace {

using Clock = std::chrono::steady_clock;
using plan_detail::ms_since;

// One half: the scheduler and its finishing search only. More attempts (and the memory-bound
// last search) would spend the time that the run's later attempts need where staging fails.
PlanResult plan_half(const RoutingGraph& graph, const std::vector<Cell>& from,
                     const std::vector<Cell>& holding, const PlanOptions& options,
                     Clock::time_point clock_start) {
  PlanOptions half = options;
  half.attempts = 1;
  half.stage = false;
  half.last_search = false;
  // Holding cells lie off the streets, so routes seldom cross one parked early; refining them
  // cost a quarter of the staging time (10-20, random-1..4 at N = 1000, a scratch build: 124-167 ms without,
  // 154-203 with, flowtime 190,921-198,002 against 197,713-206,158).
  half.avoid_goals = false;
  half.validate = false;      // the joined plan is validated as a whole
  half.reorder = false;       // the joined plan is, at the end of the outer solve()
  half.improve = false;       // likewise
  half.tail.enabled = false;  // likewise
  half.distance_metrics = false;
  half.clock_start = clock_start;
  return solve(graph, Instance{from, holding}, half);
}

// A half without the robots that hold their cell through it (still[i]): those cells are
// blocked for the others, and those robots' paths are their one cell.
PlanResult plan_half_without(const RoutingGraph& graph, const std::vector<Cell>& from,
                             const std::vector<Cell>& to, const std::vector<std::uint8_t>& still,
                             const PlanOptions& options, Clock::time_point clock_start) {
  if (std::find(still.begin(), still.end(), 1) == still.end())
    return plan_half(graph, from, to, options, clock_start);
  const Grid& grid = graph.grid();
  std::vector<std::uint8_t> free = grid.free_mask();
  std::vector<std::size_t> moving;
  std::vector<Cell> f, t;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (still[i]) {
      free[from[i]] = 0;
      continue;
    }
    moving.push_back(i);
    f.push_back(from[i]);
    t.push_back(to[i]);
  }
  const std::vector<std::uint8_t> moves = moves_between(grid, graph.move_mask(), free);
  const RoutingGraph rest = RoutingGraph::from_moves(Grid(grid.width(), grid.height(), free), moves);
  PlanResult r = plan_half(rest, f, t, options, clock_start);
  if (r.status != PlanStatus::kSolved) return r;
  std::vector<std::vector<Cell>> paths(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) paths[i] = {from[i]};
  for (std::size_t k = 0; k < moving.size(); ++k) paths[moving[k]] = std::move(r.solution.paths[k]);
  r.solution.paths = std::move(paths);
  return r;
}

}  // namespace

ScheduleResult stage_and_plan(const RoutingGraph& graph, const Instance& inst,
                              const std::vector<Cell>& holding, const std::vector<Cell>& assigned,
                              const PlanOptions& options, Clock::time_point clock_start,
                              const Termination& stop, StagingReport& report,
                              std::vector<std::vector<Cell>>* first_half) {
  const Clock::time_point t0 = Clock::now();
  report.used = true;
  ScheduleResult out;
  out.solution.variant = Variant::kStay;
  out.finish.assign(inst.size(), -1);
  const auto fail = [&](PlanStatus status, std::string message) {
    report.status = out.status = status;
    out.message = std::move(message);
    report.ms = ms_since(t0);
    return out;
  };
  report.holding_cells = holding.size();
  if (stop.time_up())
    return fail(PlanStatus::kTimeLimit, "time_limit: passed while staging assigned holding cells");
  if (assigned.empty() && holding.size() < inst.size()) {
    return fail(
        PlanStatus::kNoProgress,
        fmt::format("no_progress: staging found {} holding cells for {} robots{}", holding.size(),
                    inst.size(), options.staging.hold_in_place ? ", too few robots hold in place" : ""));
  }
  if (assigned.empty())
    return fail(PlanStatus::kNoProgress, "no_progress: staging reached no free holding cell");

  // Robots holding their start sit out the first half; those holding their goal, the second.
  std::vector<std::uint8_t> is_holding(graph.grid().size(), 0);
  for (const Cell h : holding) is_holding[h] = 1;
  std::vector<std::uint8_t> held_start(inst.size(), 0), held_goal(inst.size(), 0);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (is_holding[assigned[i]]) continue;
    held_goal[i] = assigned[i] == inst.goals[i];
    held_start[i] = assigned[i] == inst.starts[i];
    report.held_goals += held_goal[i];
    report.held_starts += held_start[i] && !held_goal[i];
  }
  PlanResult forward = plan_half_without(graph, inst.starts, assigned, held_start, options, clock_start);
  const auto half_failed = [&](const PlanResult& r, const char* which) {
    const PlanStatus s =
        r.status == PlanStatus::kTimeLimit ? PlanStatus::kTimeLimit : PlanStatus::kNoProgress;
    return fail(s, fmt::format("{}: staging, {}: {}", to_string(s), which, r.message));
  };
  report.forward_steps = forward.metrics.makespan;
  report.route_length = forward.metrics.route_length;
  if (forward.status != PlanStatus::kSolved) return half_failed(forward, "starts to holding cells");
  const PlanResult backward =
      plan_half_without(reversed_graph(graph), inst.goals, assigned, held_goal, options, clock_start);
  report.backward_steps = backward.metrics.makespan;
  report.route_length += backward.metrics.route_length;
  if (backward.status != PlanStatus::kSolved)
    return half_failed(backward, "goals to holding cells, reversed");

  out.solution.paths = join_halves(forward.solution.paths, backward.solution.paths);
  // The join holds every robot until the whole forward half is done; most need not wait.
  report.compressed = compress_plan(out.solution.paths);
  plan_detail::read_finish(inst, Variant::kStay, out.solution.paths, out.finish);
  std::int64_t makespan = 0;
  for (const std::int64_t f : out.finish) makespan = std::max(makespan, f);
  if (stop.max_steps() > 0 && makespan > stop.max_steps()) {
    out.finish.assign(inst.size(), -1);
    out.solution.paths.clear();
    return fail(PlanStatus::kStepLimit,
                fmt::format("step_limit: the staged plan takes {} steps, over the limit of {}", makespan,
                            stop.max_steps()));
  }
  report.status = out.status = PlanStatus::kSolved;
  if (first_half != nullptr) *first_half = std::move(forward.solution.paths);  // joined already
  report.ms = ms_since(t0);
  return out;
}

}  // namespace tracs
