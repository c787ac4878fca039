// Parking order inside one-way aisles: robots whose goals lie in the same one-way edge park
// deepest first (a goal on a junction counts as shallower than every goal in the edges leaving
// it). A robot at its last decision cell before its goal, while a robot with a deeper goal has
// not parked yet, would park in that robot's way and be evicted by it; instead it drives a
// loop back to that cell and asks again (bounded by max_gate_loops).
#include "scheduler_state.hpp"

namespace tracs::sched {

void build_gates(State& s) {
  const auto n = static_cast<std::int32_t>(s.robots.size());
  const std::size_t edges = s.graph.edges().size();
  s.gate_begin.assign(edges + 1, 0);
  s.goal_depth.assign(n, -1);
  for (std::int32_t i = 0; i < n; ++i) {
    const Cell g = s.robots[i].goal;
    const std::int32_t e = s.interior_edge(g);
    if (s.graph.is_junction(g)) s.goal_depth[i] = kJunctionGoal;
    if (e < 0 || s.graph.edges()[e].two_way) continue;
    const auto& cells = s.graph.edges()[e].cells;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (cells[k] == g) s.goal_depth[i] = static_cast<std::int32_t>(k);
    }
    ++s.gate_begin[e + 1];
  }
  for (std::size_t e = 0; e < edges; ++e) s.gate_begin[e + 1] += s.gate_begin[e];
  s.gate_robots.assign(s.gate_begin.back(), kNone);
  std::vector<std::int32_t> fill(s.gate_begin.begin(), s.gate_begin.end() - 1);
  for (std::int32_t i = 0; i < n; ++i) {
    if (s.goal_depth[i] < 0) continue;
    s.gate_robots[fill[s.interior_edge(s.robots[i].goal)]++] = i;
  }
}

namespace {

// Some robot with a goal deeper than `depth` in edge e has not parked yet.
bool deeper_pending(const State& s, std::int32_t e, std::int32_t robot, std::int32_t depth) {
  for (std::int32_t k = s.gate_begin[e]; k < s.gate_begin[e + 1]; ++k) {
    const std::int32_t j = s.gate_robots[k];
    if (j != robot && s.goal_depth[j] > depth && s.robots[j].phase == Phase::kMoving) return true;
  }
  return false;
}

// The robot's goal would block a robot still to park beyond it: deeper in the goal's one-way
// edge, or (for a goal on a junction) in any one-way edge leaving that junction.
bool blocks_pending(const State& s, std::int32_t robot) {
  const Cell g = s.robots[robot].goal;
  if (s.goal_depth[robot] == kJunctionGoal) {
    for (std::int32_t e : s.graph.out_edges(g)) {
      if (deeper_pending(s, e, robot, -1)) return true;
    }
    return false;
  }
  return deeper_pending(s, s.interior_edge(g), robot, s.goal_depth[robot]);
}

// No decision cell lies between the robot and its goal: this is its last chance to wait.
bool last_choice(const State& s, const Robot& r) {
  const std::size_t end = r.route.size() - 1;
  if (end - r.pos > 24) return false;
  for (std::size_t k = r.pos + 1; k < end; ++k) {
    if (s.decision[r.route[k]]) return false;
  }
  return true;
}

}  // namespace

void apply_gate(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  if (s.goal_depth[robot] == -1 || r.gate_loops >= s.opt.max_gate_loops) return;
  if (r.cell == r.goal || !last_choice(s, r) || !blocks_pending(s, robot)) return;
  const Cell next = r.route[r.pos + 1];
  // Loop back to this junction through another way out, then go on as planned.
  SearchCosts costs;
  costs.penalty = s.penalty;
  costs.penalty_scale = s.opt.loop_penalty_scale;
  for (Move m : kMoves) {
    const Cell side = s.grid.step(r.cell, m);
    if (side == kNoCell || side == next || !s.graph.allows(r.cell, side) || s.parked_at(side)) {
      continue;
    }
    if (!s.search.find(side, r.cell, costs, s.buf)) continue;
    s.buf2.assign(1, r.cell);
    s.buf2.insert(s.buf2.end(), s.buf.begin(), s.buf.end());
    s.buf2.insert(s.buf2.end(), r.route.begin() + r.pos + 1, r.route.end());
    ++r.gate_loops;
    ++s.stats.gate_loops;
    adopt_route(s, robot, s.buf2);
    return;
  }
}

}  // namespace tracs::sched
