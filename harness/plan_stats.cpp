#include "plan_stats.hpp"

#include "tracs/grid_search.hpp"

namespace tracs::harness {

PlanStats plan_stats(const Grid& grid, const Instance& inst, const Solution& sol) {
  PlanStats s;
  s.visits_per_cell.assign(grid.size(), 0);
  s.held_per_cell.assign(grid.size(), 0);
  std::size_t at_goal = 0;
  const std::size_t robots = std::min(inst.size(), sol.paths.size());
  for (std::size_t i = 0; i < robots; ++i) {
    const auto& p = sol.paths[i];
    if (p.empty()) continue;
    if (p.back() == inst.goals[i]) ++at_goal;
    std::size_t last_move = 0;  // index of the last step that entered a new cell
    for (std::size_t t = 1; t < p.size(); ++t) {
      if (p[t] != p[t - 1]) last_move = t;
    }
    for (std::size_t t = 1; t < p.size(); ++t) {
      const Cell c = p[t];
      const bool in_grid = c >= 0 && static_cast<std::size_t>(c) < grid.size();
      if (c != p[t - 1]) {
        ++s.cell_visits;
        if (in_grid) ++s.visits_per_cell[static_cast<std::size_t>(c)];
      } else if (t < last_move) {
        ++s.held_events;
        if (in_grid) ++s.held_per_cell[static_cast<std::size_t>(c)];
      }
    }
  }
  s.robots_at_goal = static_cast<std::int64_t>(at_goal);
  s.success_rate = inst.size() ? static_cast<double>(at_goal) / static_cast<double>(inst.size()) : 1.0;
  return s;
}

std::int64_t flowtime_lower_bound(const Grid& grid, const Instance& inst) {
  std::int64_t sum = 0;
  GridDistance distance(grid);  // A*: a BFS per robot costs minutes at 20,000 robots
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const std::int32_t d = distance(inst.starts[i], inst.goals[i]);
    if (d > 0) sum += d;
  }
  return sum;
}

}  // namespace tracs::harness
