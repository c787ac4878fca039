// The scheduling loop of Algorithm 2: requests, admission, cell queues, dependency chains,
// recovery, then advance time.
#include "tracs/edge_scheduler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "scheduler_state.hpp"
#include "scheduler_watchdog.hpp"

namespace tracs {

namespace sched {

State::State(const RoutingGraph& g, const SchedulerOptions& o) : graph(g), grid(g.grid()), opt(o), search(g) {
  const std::size_t cells = grid.size();
  occ.assign(cells, kNone);
  claim.assign(cells, kNone);
  claim_step.assign(cells, -1);
  freed_step.assign(cells, -1);
  penalty.assign(cells, 0);
  demand.assign(cells, 0);
  decision.assign(cells, 0);
  for (Cell c = 0; c < static_cast<Cell>(cells); ++c) {
    int out = 0;
    for (Move m : kMoves) out += (g.moves(c) & m) != 0;
    decision[c] = out > 1;
  }
  const std::size_t edges = g.edges().size();
  edge_load.assign(edges, 0);
  edge_cap.assign(edges, 1);
  edge_entry.assign(edges, std::numeric_limits<std::int64_t>::min() / 2);
  for (std::size_t e = 0; e < edges; ++e) {
    const double cap = std::floor(opt.rho * g.edges()[e].length());
    edge_cap[e] = std::max(1, static_cast<int>(cap));
  }
  const auto segs = static_cast<std::size_t>(g.segment_count());
  seg_inside.assign(segs, 0);
  seg_key.assign(segs, 0);
  seg_lane.assign(segs, 1);
  seg_ask_step.assign(segs, -1);
  seg_ask_key.assign(segs, 0);
  for (Cell c = 0; c < static_cast<Cell>(cells); ++c) {
    const std::int32_t seg = g.segment_of(c);
    if (seg < 0) continue;
    int links = 0;
    for (Move m : kMoves) {
      const Cell n = grid.step(c, m);
      links += n != kNoCell && g.segment_of(n) == seg;
    }
    if (links > 2) seg_lane[seg] = 0;  // an open two-way area, not a lane: no direction lock
  }
}

namespace {

bool route_ok(const RoutingGraph& g, const std::vector<Cell>& route, Cell start, Cell goal) {
  if (route.empty() || route.front() != start || route.back() != goal) return false;
  for (std::size_t k = 1; k < route.size(); ++k) {
    if (!g.allows(route[k - 1], route[k])) return false;
  }
  return true;
}

void arrive(State& s, std::int32_t i) {
  Robot& r = s.robots[i];
  r.counted = false;  // nothing remains of its route
  if (s.opt.variant == Variant::kStay && s.demand[r.cell] > 0 && r.holds < s.opt.max_holds &&
      hold_loop(s, i)) {
    return;  // others still have to cross this goal: keep moving, come back later
  }
  count_out(s, i);
  ++s.finished;
  r.wait = 0;
  if (s.opt.variant == Variant::kStay) {
    r.phase = Phase::kParked;
    s.penalty[r.cell] = s.opt.park_penalty;
  } else {
    r.phase = Phase::kGone;  // still on its goal at this step; the cell frees at the next one
  }
}

// Recovery after resolution: parked robots in the way leave on a loop; one of two robots that
// face each other steps aside.
void react(State& s, std::int32_t i) {
  Robot& r = s.robots[i];
  const std::int32_t o = s.occ[s.want[i]];
  if (o < 0) return;
  Robot& other = s.robots[o];
  if (other.phase == Phase::kParked) {
    if (s.req[i] == Request::kStays) yield_for(s, o, i);
    return;
  }
  if (s.req[i] != Request::kStays && s.req[i] != Request::kHeld) return;
  // Of two robots facing each other the higher id steps aside; the lower id only when the
  // other cannot (no free side cell, no way round, or out of re-routes).
  const bool facing = s.want[o] == r.cell;
  if (!facing || r.wait < s.opt.unstick_wait) return;
  if (i > o || s.stuck_aside[o] == s.t) {
    if (!step_aside(s, i, o)) s.stuck_aside[i] = s.t;
  }
}

// Each robot on its start with its route (a route that does not fit is replaced by a
// shortest one); the message when a robot has none.
std::optional<std::string> load_robots(State& s, const Instance& inst,
                                       std::vector<std::vector<Cell>>& routes) {
  const auto n = static_cast<std::int32_t>(inst.size());
  s.robots.resize(n);
  s.want.assign(n, kNoCell);
  s.req.assign(n, Request::kNone);
  s.stack_at.assign(n, 0);
  s.next_claimant.assign(n, kNone);
  s.stuck_aside.assign(n, -1);
  for (std::int32_t i = 0; i < n; ++i) {
    Robot& r = s.robots[i];
    r.cell = inst.starts[i];
    r.goal = inst.goals[i];
    if (!s.grid.is_free(r.cell) || !s.grid.is_free(r.goal) || s.occ[r.cell] >= 0) {
      throw std::invalid_argument(fmt::format("EdgeScheduler::run: robot {} has a bad or shared start", i));
    }
    s.occ[r.cell] = i;
    r.route = std::move(routes[i]);
    if (!route_ok(s.graph, r.route, r.cell, r.goal) &&
        !s.search.find(r.cell, r.goal, SearchCosts{}, r.route)) {
      const Point a = s.grid.point(r.cell);
      const Point b = s.grid.point(r.goal);
      return fmt::format("robot {}: no route from ({},{}) to ({},{}) along the allowed moves", i, a.x, a.y,
                         b.x, b.y);
    }
    r.path.reserve(r.route.size() + r.route.size() / 2 + 8);
    r.path.push_back(r.cell);
  }
  return std::nullopt;
}

// Demand along every route, then the robots that start on their goals arrive at once.
void start_robots(State& s, std::vector<std::int32_t>& vanishing) {
  const auto n = static_cast<std::int32_t>(s.robots.size());
  for (std::int32_t i = 0; i < n; ++i) {
    if (s.robots[i].route.size() > 1) add_demand(s, i);
  }
  for (std::int32_t i = 0; i < n; ++i) {
    if (s.robots[i].route.size() == 1) {
      arrive(s, i);
      if (s.robots[i].phase == Phase::kMoving) count_in(s, i);
      // A robot that starts on its goal leaves the floor (vanish) like any other arrival.
      if (s.robots[i].phase == Phase::kGone) vanishing.push_back(i);
    } else {
      count_in(s, i);
    }
  }
  if (s.opt.variant == Variant::kStay && s.opt.parking_order) build_gates(s);
}

// Requests: the next cell of every moving robot's route (detours first, where cheap). Only
// these robots can move this step, so the loops up to the moves run over them alone.
void request_moves(State& s) {
  s.active.clear();
  const auto n = static_cast<std::int32_t>(s.robots.size());
  for (std::int32_t i = 0; i < n; ++i) {
    Robot& r = s.robots[i];
    if (r.phase != Phase::kMoving) {
      s.want[i] = kNoCell;
      s.req[i] = Request::kNone;
      continue;
    }
    s.active.push_back(i);
    if (s.opt.variant == Variant::kStay && s.decision[r.cell]) {
      if (s.opt.parking_order) apply_gate(s, i);
      if (s.opt.detours) try_detour(s, i);
    }
    s.want[i] = r.route[r.pos + 1];
    s.req[i] = Request::kAsked;
  }
  for (const std::int32_t i : s.active) {
    if (s.req[i] == Request::kAsked && !admit(s, i)) s.req[i] = Request::kHeld;
  }
}

// The robots whose moves were granted go to `movers`; the others wait, and those still held
// try the recovery moves.
void sort_moves(State& s, std::vector<std::int32_t>& movers) {
  movers.clear();
  for (const std::int32_t i : s.active) {
    if (s.want[i] == kNoCell) continue;
    Robot& r = s.robots[i];
    if (s.req[i] == Request::kMoves) {
      movers.push_back(i);
      r.wait = 0;
    } else {
      ++s.stats.contention_events;
      ++r.wait;
    }
  }
  for (auto it = s.active.rbegin(); it != s.active.rend(); ++it) {  // higher ids step aside first
    const std::int32_t i = *it;
    if (s.want[i] != kNoCell && s.req[i] != Request::kMoves) react(s, i);
  }
}

// The granted moves (all cells vacated first), then every moving robot's step on its path and
// the arrivals.
void advance(State& s, const std::vector<std::int32_t>& movers, std::vector<std::int32_t>& vanishing) {
  for (std::int32_t i : movers) s.occ[s.robots[i].cell] = kNone;
  for (std::int32_t i : movers) {
    Robot& r = s.robots[i];
    const Cell from = r.cell;
    r.cell = r.route[++r.pos];
    s.occ[r.cell] = i;
    on_moved(s, i, from);
    advance_demand(s, i);
  }
  s.stats.moves += static_cast<std::int64_t>(movers.size());
  const auto n = static_cast<std::int32_t>(s.robots.size());
  for (std::int32_t i = 0; i < n; ++i) {
    Robot& r = s.robots[i];
    if (r.phase != Phase::kMoving) continue;
    r.path.push_back(r.cell);
    // Under vanish a robot leaves the floor the step it first reaches its goal (SPEC §1), also
    // where its route runs over the goal first (into a two-way lane past it, and back).
    if (s.opt.variant == Variant::kVanish && r.cell == r.goal &&
        static_cast<std::size_t>(r.pos) + 1 < r.route.size()) {
      drop_demand(s, i);
      r.route.resize(static_cast<std::size_t>(r.pos) + 1);
    }
    if (static_cast<std::size_t>(r.pos) + 1 == r.route.size()) {
      arrive(s, i);
      if (r.phase == Phase::kGone) vanishing.push_back(i);
    }
  }
}

}  // namespace

}  // namespace sched

EdgeScheduler::EdgeScheduler(const RoutingGraph& graph, SchedulerOptions options)
    : graph_(&graph), options_(options) {
  if (!(options_.rho > 0.0 && options_.rho <= 1.0)) {
    throw std::invalid_argument("EdgeScheduler: rho must be in (0, 1]");
  }
  if (options_.headway < 0) throw std::invalid_argument("EdgeScheduler: headway must be >= 0");
}

ScheduleResult EdgeScheduler::run(const Instance& inst, std::vector<std::vector<Cell>> routes,
                                  const Termination& stop) const {
  using namespace sched;
  const auto n = static_cast<std::int32_t>(inst.size());
  if (routes.size() != inst.size() || inst.goals.size() != inst.size()) {
    throw std::invalid_argument("EdgeScheduler::run: one route per robot expected");
  }
  State s(*graph_, options_);
  ScheduleResult out;
  out.solution.variant = options_.variant;
  if (auto no_route = load_robots(s, inst, routes)) {
    out.status = PlanStatus::kNoRoute;
    out.message = std::move(*no_route);
    return out;
  }
  std::vector<std::int32_t> vanishing;
  start_robots(s, vanishing);
  Watchdog watchdog(s);
  std::vector<std::int32_t> movers;
  for (;; ++s.t) {
    for (std::int32_t i : vanishing) s.occ[s.robots[i].cell] = kNone;
    vanishing.clear();
    if (s.finished == n) break;
    if (auto why = stop.check(s.t)) {
      out.status = *why;
      out.message = fmt::format("{} at step {} with {} of {} robots unfinished: {}", to_string(*why), s.t,
                                n - s.finished, n, describe_unfinished(s, 8));
      break;
    }
    if (auto why = watchdog.check(s)) {
      out.status = PlanStatus::kNoProgress;
      out.message = *why;
      break;
    }
    request_moves(s);
    resolve_moves(s);
    sort_moves(s, movers);
    advance(s, movers, vanishing);
    watchdog.observe(s, !movers.empty());
  }
  s.stats.steps = s.t;
  out.finish.assign(n, -1);
  out.solution.paths.resize(n);
  for (std::int32_t i = 0; i < n; ++i) {
    Robot& r = s.robots[i];
    if (r.phase != Phase::kMoving) out.finish[i] = static_cast<std::int64_t>(r.path.size()) - 1;
    out.solution.paths[i] = std::move(r.path);
  }
  out.stats = s.stats;
  if (s.finished == n) out.status = PlanStatus::kSolved;
  return out;
}

}  // namespace tracs
