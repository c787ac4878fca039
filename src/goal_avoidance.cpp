#include "tracs/goal_avoidance.hpp"

#include <algorithm>
#include <limits>

#include "tracs/cell_search.hpp"

namespace tracs {

namespace {

constexpr std::int32_t kNever = std::numeric_limits<std::int32_t>::max() / 2;

// First index k > from whose cell is another robot's goal, parked by step k; -1 if none.
std::int32_t first_late(const std::vector<Cell>& route, std::size_t from,
                        const std::vector<std::int32_t>& park_time, Cell own_goal) {
  for (std::size_t k = from; k + 1 < route.size(); ++k) {
    const Cell c = route[k];
    if (c != own_goal && park_time[c] <= static_cast<std::int32_t>(k)) {
      return static_cast<std::int32_t>(k);
    }
  }
  return -1;
}

std::int64_t count_late(const std::vector<std::vector<Cell>>& routes, const Instance& inst,
                        const std::vector<std::int32_t>& park_time) {
  std::int64_t n = 0;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    for (std::size_t k = 1; k + 1 < routes[i].size(); ++k) {
      const Cell c = routes[i][k];
      n += c != inst.goals[i] && park_time[c] <= static_cast<std::int32_t>(k);
    }
  }
  return n;
}

}  // namespace

GoalAvoidReport avoid_parked_goals(const RoutingGraph& graph, const Instance& inst,
                                   std::vector<std::vector<Cell>>& routes, const GoalAvoidOptions& options,
                                   const Termination* stop) {
  GoalAvoidReport report;
  std::vector<std::int32_t> park_time(graph.grid().size(), kNever);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    park_time[inst.goals[i]] =
        std::max<std::int32_t>(0, static_cast<std::int32_t>(routes[i].size()) - 1 - options.slack);
  }
  report.late_crossings_before = count_late(routes, inst, park_time);
  CellSearch search(graph);
  std::vector<Cell> tail;
  for (int pass = 0; pass < options.passes; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < inst.size(); ++i) {
      if (stop != nullptr && i % 64 == 0 && stop->time_up()) {
        report.interrupted = true;
        break;
      }
      std::vector<Cell>& route = routes[i];
      std::size_t from = 1;
      for (int repair = 0; repair < options.repairs_per_route; ++repair) {
        const std::int32_t k = first_late(route, from, park_time, inst.goals[i]);
        if (k < 0) break;
        // Re-plan from the last cell before the crossing where the robot has a choice.
        std::int32_t a = k - 1;
        while (a > 0) {
          int out = 0;
          for (Move m : kMoves) out += (graph.moves(route[a]) & m) != 0;
          if (out > 1) break;
          --a;
        }
        const SearchCosts costs{{}, park_time, options.park_penalty, a};
        from = static_cast<std::size_t>(k) + 1;
        if (!search.find(route[a], inst.goals[i], costs, tail, options.max_expansions)) continue;
        if (std::equal(tail.begin(), tail.end(), route.begin() + a, route.end())) continue;
        route.resize(a);
        route.insert(route.end(), tail.begin(), tail.end());
        park_time[inst.goals[i]] =
            std::max<std::int32_t>(0, static_cast<std::int32_t>(route.size()) - 1 - options.slack);
        ++report.rerouted;
        changed = true;
        from = static_cast<std::size_t>(a) + 1;
        // The new tail avoided what it could: look past the next crossing it kept.
        const std::int32_t kept = first_late(route, from, park_time, inst.goals[i]);
        if (kept < 0) break;
        from = static_cast<std::size_t>(kept) + 1;
      }
    }
    if (!changed || report.interrupted) break;
  }
  report.late_crossings_after = count_late(routes, inst, park_time);
  return report;
}

}  // namespace tracs
