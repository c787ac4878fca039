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
  o.replan_first_half = false;
  const std::int64_t flowtime = std::accumulate(finish.begin(), finish.end(), std::int64_t{0});
  const bool covered = 2 * inst.size() <= options.iterations * search.neighborhood;
  if (options.above > 0 && covered &&
      flowtime_above_bound(graph.grid(), inst, flowtime, options.above, stop)) {
    // A long plan gets the neighbourhoods straight from it: replanned first, the 144 regular
    // stress plans above 3x (session 27) summed to 1,065,400 instead of 1,076,200, about even,
    // and a replanned plan leaves less to them on some (stress seed 1899: 5,382 -> 2,595 from
    // the staged plan, 3,042 from the replanned 3,565).
    o.iterations = options.iterations;
    ImproveReport report = improve_plan(graph, inst, paths, o, stop);
    report.used = true;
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
