// Demand: per cell, the robots on their way to their goals whose remaining route crosses it
// (their current cell and their goal excluded). A robot arriving on a goal still in demand
// would only be evicted again, so (stay) it keeps moving on a loop instead of parking there.
// Robots on such loops do not count: they can wait for a goal, the others cannot.
#include "scheduler_state.hpp"

namespace tracs::sched {

void add_demand(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  if (r.counted) return;
  r.counted = true;
  for (std::size_t k = r.pos + 1; k + 1 < r.route.size(); ++k) ++s.demand[r.route[k]];
}

void drop_demand(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  if (!r.counted) return;
  r.counted = false;
  for (std::size_t k = r.pos + 1; k + 1 < r.route.size(); ++k) --s.demand[r.route[k]];
}

// After robot moved to route[pos].
void advance_demand(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  if (r.counted && static_cast<std::size_t>(r.pos) + 1 < r.route.size()) --s.demand[r.route[r.pos]];
}

}  // namespace tracs::sched
