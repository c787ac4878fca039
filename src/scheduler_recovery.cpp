// Keeping the fleet moving under `stay`: detours around parked robots when cheap, loops that
// take a parked robot away from its goal and back when another robot must cross it, and a step
// aside for one of two robots that face each other.
#include <algorithm>
#include <limits>

#include "scheduler_state.hpp"

namespace tracs::sched {

void adopt_route(State& s, std::int32_t robot, std::vector<Cell>& route) {
  Robot& r = s.robots[robot];
  const bool counted = r.counted;
  drop_demand(s, robot);
  r.route.swap(route);
  r.pos = 0;
  if (counted) add_demand(s, robot);
  if (r.seg >= 0) {  // the traversal key may change with the route
    r.seg_key = segment_key(s, robot, 0);
    if (s.seg_inside[r.seg] == 1) {
      s.seg_key[r.seg] = r.seg_key;
    } else if (s.seg_key[r.seg] != r.seg_key) {
      s.seg_key[r.seg] = kMixedKey;
    }
  }
}

void try_detour(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  // A robot leaving its goal on a loop keeps the loop: a search to the goal would end it.
  if (r.reroutes >= s.opt.max_reroutes || r.cell == r.goal) return;
  const auto end = std::min<std::size_t>(r.route.size(), r.pos + 1 + s.opt.lookahead);
  Cell blocked = kNoCell;
  for (std::size_t k = r.pos + 1; k < end; ++k) {
    if (s.parked_at(r.route[k])) {
      blocked = r.route[k];
      break;
    }
  }
  if (blocked == kNoCell || blocked == r.detour_seen) return;
  r.detour_seen = blocked;
  // Robots on a loop back to their goal can afford long ways round: evicting from a loop is
  // how evictions would cascade.
  SearchCosts costs;
  costs.penalty = s.penalty;
  costs.penalty_scale = r.counted ? 1 : s.opt.loop_penalty_scale;
  if (!s.search.find(r.cell, r.goal, costs, s.buf)) return;
  if (std::find(s.buf.begin(), s.buf.end(), blocked) != s.buf.end()) return;  // no way around
  ++r.reroutes;
  ++s.stats.detours;
  adopt_route(s, robot, s.buf);
}

namespace {

// The part of the blocker's route the parked robot drives ahead of it: up to the first decision
// cell outside the parked robot's two-way segment. Empty when the blocker ends inside it.
bool lead_part(const State& s, const Robot& blocker, Cell goal, std::vector<Cell>& out) {
  out.clear();
  const std::int32_t seg = s.graph.segment_of(goal);
  for (std::size_t k = blocker.pos + 2; k < blocker.route.size(); ++k) {
    const Cell c = blocker.route[k];
    out.push_back(c);
    const bool outside = seg < 0 || s.graph.segment_of(c) != seg;
    if (outside && s.decision[c]) return true;
    if (outside && k + 1 == blocker.route.size()) return true;
  }
  return !out.empty() && (seg < 0 || s.graph.segment_of(out.back()) != seg);
}

// A cell next to `from` outside segment `seg`, other than `not_this`; kNoCell when none.
Cell way_out(const State& s, Cell from, std::int32_t seg, Cell not_this) {
  for (Move m : kMoves) {
    const Cell n = s.grid.step(from, m);
    if (n != kNoCell && n != not_this && s.graph.allows(from, n) &&
        (seg < 0 || s.graph.segment_of(n) != seg)) {
      return n;
    }
  }
  return kNoCell;
}

}  // namespace

void yield_for(State& s, std::int32_t parked, std::int32_t blocker) {
  Robot& p = s.robots[parked];
  const Robot& b = s.robots[blocker];
  const Cell goal = p.cell;
  std::vector<Cell>& loop = s.buf2;
  loop.assign(1, goal);
  if (lead_part(s, b, goal, s.buf)) {
    // Drive ahead of the blocker, then back to the goal.
    loop.insert(loop.end(), s.buf.begin(), s.buf.end());
  } else {
    // The blocker ends deeper in this two-way segment: leave it the way the blocker came (the
    // blocker steps aside), then come back after it.
    const Cell out = way_out(s, b.cell, s.graph.segment_of(goal), goal);
    if (out == kNoCell || !s.search.find(goal, b.cell, SearchCosts{}, s.buf)) return;
    loop.assign(s.buf.begin(), s.buf.end());
    loop.push_back(out);
  }
  const std::int32_t saved = s.penalty[goal];
  s.penalty[goal] = 0;
  // The way back avoids parked robots hard: evicting one from a loop is how a "hole" would
  // chase around a ring of goals forever.
  SearchCosts costs;
  costs.penalty = s.penalty;
  costs.penalty_scale = s.opt.loop_penalty_scale;
  const bool back = s.search.find(loop.back(), goal, costs, s.buf);
  s.penalty[goal] = saved;
  if (!back) return;
  loop.insert(loop.end(), s.buf.begin() + 1, s.buf.end());
  // Replay the parked steps into the path, then drive the loop.
  while (p.path.size() < static_cast<std::size_t>(s.t) + 1) p.path.push_back(goal);
  p.phase = Phase::kMoving;
  p.wait = 0;
  p.detour_seen = kNoCell;
  s.penalty[goal] = 0;
  --s.finished;
  ++s.stats.yields;
  p.route.swap(loop);
  p.pos = 0;
  count_in(s, parked);
  if (s.opt.loops_count_as_demand) add_demand(s, parked);
}

bool hold_loop(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  const Cell goal = r.cell;
  SearchCosts costs;
  costs.penalty = s.penalty;
  costs.penalty_scale = s.opt.loop_penalty_scale;
  std::size_t best = 0;
  for (Move m : kMoves) {
    const Cell n = s.grid.step(goal, m);
    if (n == kNoCell || !s.graph.allows(goal, n) || s.parked_at(n)) continue;
    if (!s.search.find(n, goal, costs, s.buf)) continue;
    if (best == 0 || s.buf.size() < best) {
      best = s.buf.size();
      s.buf2.assign(1, goal);
      s.buf2.insert(s.buf2.end(), s.buf.begin(), s.buf.end());
    }
  }
  if (best == 0) return false;
  ++r.holds;
  ++s.stats.holds;
  r.route.swap(s.buf2);
  r.pos = 0;
  if (s.opt.loops_count_as_demand) add_demand(s, robot);
  return true;
}

bool step_aside(State& s, std::int32_t robot, std::int32_t other) {
  Robot& r = s.robots[robot];
  const Robot& o = s.robots[other];
  const Cell avoid = o.cell;
  if (r.reroutes >= s.opt.max_reroutes) return false;
  // A side cell the other robot is not about to drive through: there it can pass.
  auto on_its_way = [&](Cell c) {
    const std::size_t end = std::min<std::size_t>(o.route.size(), o.pos + 4);
    return std::find(o.route.begin() + o.pos + 1, o.route.begin() + end, c) != o.route.begin() + end;
  };
  // A side cell on the other's way only helps if the robot drives on from it, ahead of the
  // other, instead of coming straight back.
  const std::int32_t saved = s.penalty[avoid];
  s.penalty[avoid] = std::numeric_limits<std::int32_t>::max() / 4;
  bool found = false;
  for (Move m : kMoves) {
    const Cell n = s.grid.step(r.cell, m);
    if (n == kNoCell || n == avoid || !s.graph.allows(r.cell, n) || s.occ[n] >= 0) continue;
    if (!s.search.find(n, r.goal, s.penalty, s.buf)) continue;
    if (on_its_way(n) && s.buf.size() > 1 && s.buf[1] == r.cell) continue;
    found = true;
    break;
  }
  s.penalty[avoid] = saved;
  if (!found) return false;
  s.buf.insert(s.buf.begin(), r.cell);
  ++r.reroutes;
  ++s.stats.step_asides;
  adopt_route(s, robot, s.buf);
  return true;
}

}  // namespace tracs::sched
