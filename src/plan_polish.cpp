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

ImproveReport polish_plan(const RoutingGraph& graph, const Instance& inst,
                          std::vector<std::vector<Cell>>& paths, const std::vector<std::int64_t>& finish,
                          const PolishOptions& options, const ImproveOptions& search,
                          const Termination* stop) {
  if (options.above <= 0 || 2 * inst.size() > options.iterations * search.neighborhood) return {};
  const std::int64_t flowtime = std::accumulate(finish.begin(), finish.end(), std::int64_t{0});
  if (!flowtime_above_bound(graph.grid(), inst, flowtime, options.above, stop)) return {};
  ImproveOptions o = search;
  o.time_s = 0;
  o.iterations = options.iterations;
  o.threads = 1;
  o.replan_first_half = false;  // a staged plan's first half is kept only for --improve
  ImproveReport report = improve_plan(graph, inst, paths, o, stop);
  report.used = true;
  return report;
}

}  // namespace tracs
