// The bounded polish of long stay plans (plan_polish.hpp).
#include "tracs/plan_polish.hpp"

#include <numeric>

#include "tracs/grid_search.hpp"

namespace tracs {

bool flowtime_above_bound(const Grid& grid, const Instance& inst, std::int64_t flowtime, double factor,
                          const Termination* stop) {
  const auto enough = [&](std::int64_t bound) { return factor * static_cast<double>(bound) >= flowtime; };
  // Manhattan sums first: the grid searches run only where they could still tell (on the MovingAI
  // warehouses the Manhattan sum is within 0.1% of the bound, so staged plans never need one).
  std::vector<std::int64_t> manhattan(inst.size());
  for (std::size_t i = 0; i < inst.size(); ++i) manhattan[i] = grid.manhattan(inst.starts[i], inst.goals[i]);
  std::int64_t rest = std::accumulate(manhattan.begin(), manhattan.end(), std::int64_t{0});
  if (enough(rest)) return false;
  GridDistance distance(grid);
  std::int64_t exact = 0;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if ((i & 63) == 0 && stop != nullptr && stop->time_up()) return false;
    const std::int32_t d = distance(inst.starts[i], inst.goals[i]);
    rest -= manhattan[i];
    exact += d > 0 ? d : 0;
    if (enough(exact + rest)) return false;
  }
  return true;
}

namespace {

// `second`, a pass that went on from where `first` ended, taken into `first`.
void append_pass(ImproveReport& first, const ImproveReport& second) {
  first.iterations += second.iterations;
  first.accepted += second.accepted;
  for (std::size_t k = 0; k < first.accepted_by.size(); ++k) first.accepted_by[k] += second.accepted_by[k];
  first.accepted_small_cap += second.accepted_small_cap;
  first.flowtime_after = second.flowtime_after;
  first.cut_short = first.cut_short || second.cut_short;
  for (const auto& [ms, flowtime] : second.trace) first.trace.emplace_back(first.ms + ms, flowtime);
  first.ms += second.ms;
}

}  // namespace

bool polish_replans(const PolishOptions& options, const Grid& grid, std::size_t robots) {
  return robots > 0 && robots * grid.free_count() <= options.replan_up_to;
}

ImproveReport polish_plan(const RoutingGraph& graph, const Instance& inst,
                          std::vector<std::vector<Cell>>& paths, const std::vector<std::int64_t>& finish,
                          const PolishOptions& options, const ImproveOptions& search, const Termination* stop,
                          const std::vector<std::vector<Cell>>* first_half) {
  ImproveOptions o = search;
  o.time_s = 0;  // bounded by count alone, so that the plan is the same on any host
  o.threads = 1;
  const std::int64_t flowtime = std::accumulate(finish.begin(), finish.end(), std::int64_t{0});
  const auto covered = [&](std::size_t neighborhood) {
    return neighborhood > 0 && 2 * inst.size() <= options.iterations * neighborhood;
  };
  if (options.above > 0 && covered(search.neighborhood) &&
      flowtime_above_bound(graph.grid(), inst, flowtime, options.above, stop)) {
    // A long plan gets the neighbourhoods straight from it: replanned first, the 144 regular
    // stress plans above 3x (session 27) summed to 1,065,400 instead of 1,076,200, about even,
    // and a replanned plan leaves less to them on some (stress seed 1899: 5,382 -> 2,595 from
    // the staged plan, 3,042 from the replanned 3,565).
    o.iterations = options.iterations;
    ImproveReport report = improve_plan(graph, inst, paths, o, stop);
    report.used = true;
    // Still long: some puzzles keep nothing of neighbourhoods as large as their fleet, which
    // smaller ones solve (stress seed 984, 9 robots on a ring: 64x the bound after 200 of 8
    // robots, 5.4x after 200 more of 4).
    if (covered(options.retry_neighborhood) &&
        flowtime_above_bound(graph.grid(), inst, report.flowtime_after, options.above, stop)) {
      o.neighborhood = options.retry_neighborhood;
      append_pass(report, improve_plan(graph, inst, paths, o, stop));
    }
    return report;
  }
  if (first_half == nullptr || !polish_replans(options, graph.grid(), inst.size())) return {};
  o.iterations = 0;  // with no time bound either: the replanning alone
  o.replan_first_half = true;
  ImproveReport report = improve_plan(graph, inst, paths, o, stop, first_half);
  report.used = true;
  return report;
}

}  // namespace tracs
