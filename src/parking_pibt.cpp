// Safe parking (parking_pibt.hpp): PIBT over the robots not yet released, and the run loop.
#include "tracs/parking_pibt.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "parking_state.hpp"
#include "pibt_rank.hpp"
#include "pibt_swap.hpp"

namespace tracs::parking {

// Robot i's cost of standing on u next: its distance to its goal around the walls, kClosed for a
// dead end it may not enter now or a cell another robot has reserved, kUnreachable for walls.
std::uint32_t SafeParking::cost(std::size_t i, std::int32_t u) {
  if (blocked_[u]) return kUnreachable;
  const auto refresh = [&](std::int64_t max_age) {
    if (table_ver_[i] >= 0 && version_ - table_ver_[i] < max_age) return;
    dist_.reset(i);
    table_ver_[i] = version_;
  };
  refresh(opt_.refresh_parks);
  if (!bwd_[u]) {  // a dead end: only with a fresh table (older ones may lead through walls)
    refresh(1);
    const bool inside = !bwd_[pos_[i]];
    if (!inside && (pocket_load_[pocket_[u]] > 0 || !statically_releasable(i))) return kClosed;
  }
  const std::int32_t owner = claim_owner_[u];
  if (owner >= 0 && owner != static_cast<std::int32_t>(i) && claim_owner_[pos_[i]] != owner) return kClosed;
  return dist_.get(i, u);
}

// PIBT for robot i (pibt.cpp has the plain version): the free next cell closest to its goal,
// pushing its occupant on; a robot turned away by kClosed ranks waiting last.
bool SafeParking::push(std::int32_t i) {
  const std::int32_t v = pos_[i];
  const auto claim_cell = [&](std::int32_t u) {
    next_[i] = u;
    occ_next_[u] = i;
    if (u != v && bwd_[v] && !bwd_[u]) ++pocket_load_[pocket_[u]];  // entering a dead end
  };
  if (v == goal_[i] && occ_next_[v] < 0) {
    claim_cell(v);
    return true;
  }
  Candidates cand;
  for (std::int32_t u : moves_->out(v)) cand.cell[cand.count++] = u;
  cand.cell[cand.count++] = v;
  bool closed = false;
  for (std::size_t c = 0; c < cand.count; ++c) {
    cand.cost[c] = cost(static_cast<std::size_t>(i), cand.cell[c]);
    if (cand.cost[c] == kClosed) {
      cand.cost[c] = kUnreachable;
      closed = true;
    }
  }
  if (closed) cand.cost[cand.count - 1] = kClosed;  // waiting at the door would block the way in
  std::array<std::size_t, 5> idx = rank_candidates(cand, occ_, tie_);
  std::int32_t pull = -1;
  if (opt_.swap) {
    const auto dist = [this](std::int32_t r, std::int32_t c) { return cost(static_cast<std::size_t>(r), c); };
    pull = SwapRule(*moves_, occ_, goal_, next_, dist, &blocked_).partner(i, v, cand.cell[idx[0]]);
    if (pull >= 0) std::reverse(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(cand.count));
  }
  for (std::size_t c = 0; c < cand.count; ++c) {
    const std::int32_t u = cand.cell[idx[c]];
    if (u != v && cand.cost[idx[c]] >= kClosed) continue;
    if (occ_next_[u] >= 0) continue;
    const std::int32_t j = occ_[u];
    if (j >= 0 && next_[j] == v) continue;  // would swap with j
    claim_cell(u);
    if (j >= 0 && u != v && next_[j] == -1 && !push(j)) continue;  // j could not make way
    // The pulled robot follows into v, if the rules let it in.
    if (c == 0 && pull >= 0 && next_[pull] == -1 && occ_next_[v] < 0 &&
        cost(static_cast<std::size_t>(pull), v) < kClosed) {
      if (bwd_[pos_[pull]] && !bwd_[v]) ++pocket_load_[pocket_[v]];
      next_[pull] = v;
      occ_next_[v] = pull;
    }
    return true;
  }
  next_[i] = v;
  occ_next_[v] = i;
  return false;
}

void SafeParking::step(std::int64_t t) {
  std::fill(robot_at_.begin(), robot_at_.end(), -1);
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (!parked_[i]) robot_at_[pos_[i]] = static_cast<std::int32_t>(i);
  }
  count_pocket_loads();
  release_phase(t);
  update_claims(t);
  order_.clear();
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (parked_[i]) continue;
    order_.push_back(static_cast<std::int32_t>(i));
    occ_[pos_[i]] = static_cast<std::int32_t>(i);
    next_[i] = -1;
    // Priority grows while a robot is away from its goal (PIBT).
    priority_[i] = pos_[i] != goal_[i] ? priority_[i] + 1 : priority_[i] - std::floor(priority_[i]);
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::int32_t a, std::int32_t b) { return priority_[a] > priority_[b]; });
  for (std::int32_t i : order_) {
    if (next_[i] == -1) push(i);
  }
  for (std::int32_t i : order_) occ_[pos_[i]] = -1;
  for (std::int32_t i : order_) {
    occ_next_[next_[i]] = -1;
    if (pos_[i] != next_[i]) moved_at_[i] = t + 1;
    pos_[i] = next_[i];
  }
}

bool SafeParking::all_at_goal() const {
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (pos_[i] != goal_[i]) return false;
  }
  return true;
}

void SafeParking::report(ParkingReport& rep) const {
  rep.parked = parked_count_;
  rep.at_goal = 0;
  for (std::size_t i = 0; i < goal_.size(); ++i) rep.at_goal += pos_[i] == goal_[i];
  rep.released = parked_;
  rep.group_parks = group_parks_;
  rep.release_tests = release_tests_;
}

}  // namespace tracs::parking

namespace tracs {

ParkingReport park_with_pibt(const RoutingGraph& graph, const std::vector<Cell>& starts,
                             const std::vector<Cell>& goals, const ParkingOptions& options,
                             const Termination& stop, std::vector<std::vector<Cell>>& paths) {
  const auto t0 = std::chrono::steady_clock::now();
  ParkingReport rep;
  const MoveTable moves(graph);
  const std::size_t n = goals.size();
  paths.assign(n, {});
  const double table_mb =
      static_cast<double>(n) * static_cast<double>(moves.size()) * 4.0 / (1024.0 * 1024.0);
  if (table_mb > static_cast<double>(options.max_memory_mb)) {
    rep.status = PlanStatus::kNoProgress;
    return rep;
  }
  rep.used = true;
  parking::SafeParking run(moves, moves.ids(starts), moves.ids(goals), options);
  for (std::size_t i = 0; i < n; ++i) paths[i].push_back(starts[i]);
  // Bounded: every stall_steps steps at least one more robot is released, at most n times.
  std::int64_t t = 0, last_release = 0;
  std::size_t released = 0;
  while (!run.all_at_goal()) {
    if (const auto why = stop.check(t)) {  // as the scheduler: before making step t -> t + 1
      rep.status = *why;
      break;
    }
    if (t - last_release > options.stall_steps) {
      rep.status = PlanStatus::kNoProgress;
      break;
    }
    run.step(t);
    ++t;
    if (run.parked() != released) {
      released = run.parked();
      last_release = t;
    }
    for (std::size_t i = 0; i < n; ++i) paths[i].push_back(moves.cell(run.positions()[i]));
  }
  run.report(rep);
  if (rep.status != PlanStatus::kSolved) rep.stall = run.describe_stall(graph.grid(), t);
  rep.steps = t;
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace tracs
