// The release rule of safe parking (parking_pibt.hpp): when may a robot on its goal become a
// wall for good?
#include <algorithm>

#include "parking_state.hpp"

namespace tracs::parking {

SafeParking::SafeParking(const MoveTable& moves, std::vector<std::int32_t> starts,
                         std::vector<std::int32_t> goals, const ParkingOptions& options)
    : moves_(&moves), opt_(options), pos_(std::move(starts)), goal_(std::move(goals)), dist_(moves, goal_) {
  const std::size_t n = goal_.size(), cells = static_cast<std::size_t>(moves.size());
  parked_.assign(n, 0);
  blocked_.assign(cells, 0);
  dist_.set_blocked(&blocked_);
  // The reference cell: nobody's goal (never walled), with the most moves in and out.
  Mask is_goal(cells, 0);
  for (std::int32_t g : goal_) is_goal[g] = 1;
  std::size_t best = 0;
  for (std::int32_t v = 0; v < moves.size(); ++v) {
    const std::size_t deg = moves.in(v).size() + moves.out(v).size();
    if (!is_goal[v] && (ref_ < 0 || deg > best)) {
      ref_ = v;
      best = deg;
    }
  }
  table_ver_.assign(n, -1);
  static_ver_.assign(n, -1);
  static_ok_.assign(n, 0);
  checked_ver_.assign(n, -1);
  checked_step_.assign(n, -1000);
  robot_at_.assign(cells, -1);
  claim_owner_.assign(cells, -1);
  shadow_.resize(n);
  shadow_ver_.assign(n, -1);
  claim_step_.assign(n, 0);
  claimed_.assign(n, 0);
  priority_.assign(n, 0);
  occ_.assign(cells, -1);
  occ_next_.assign(cells, -1);
  next_.assign(n, -1);
  moved_at_.assign(n, 0);
  stamp_of_.assign(cells, 0);
  Rng rng(options.seed);
  tie_.resize(cells);
  for (double& t : tie_) t = rng.uniform();
  reach(fwd_, true);
  reach(bwd_, false);
  label_pockets();
  // Farther robots first at the start, below any priority earned by waiting (as in LaCAM).
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t d = dist_.get(i, pos_[i]);
    priority_[i] = d == kUnreachable ? 0.0F : static_cast<float>(d) / static_cast<float>(moves.size() + 1);
  }
}

void SafeParking::reach(Mask& mark, bool forward) {
  mark.assign(static_cast<std::size_t>(moves_->size()), 0);
  if (ref_ < 0) return;  // every cell is a goal: nothing is ever released
  queue_.assign(1, ref_);
  mark[ref_] = 1;
  for (std::size_t h = 0; h < queue_.size(); ++h) {
    for (std::int32_t u : forward ? moves_->out(queue_[h]) : moves_->in(queue_[h])) {
      if (mark[u] || blocked_[u]) continue;
      mark[u] = 1;
      queue_.push_back(u);
    }
  }
}

bool SafeParking::path_exists(std::int32_t from, std::int32_t to) {
  if (from == to) return true;
  if (++stamp_ == 0) {
    std::fill(stamp_of_.begin(), stamp_of_.end(), 0);
    stamp_ = 1;
  }
  queue_.assign(1, from);
  stamp_of_[from] = stamp_;
  for (std::size_t h = 0; h < queue_.size(); ++h) {
    for (std::int32_t u : moves_->out(queue_[h])) {
      if (stamp_of_[u] == stamp_ || blocked_[u]) continue;
      if (u == to) return true;
      stamp_of_[u] = stamp_;
      queue_.push_back(u);
    }
  }
  return false;
}

// With robot i's goal walled, is every other unreleased goal still reached from ref_?
bool SafeParking::goals_stay_reachable(std::size_t i) { return goal_cut_off_by(i) < 0; }

// The first unreleased goal that robot i's parked goal would cut off from ref_, -1 if none.
std::int32_t SafeParking::goal_cut_off_by(std::size_t i) {
  walled_.assign(1, goal_[i]);
  return goal_cut_off_by_walls();
}

// With the cells of walled_ walled too, the first unreleased robot whose goal (not itself one of
// them) is cut off from ref_, -1 if none.
std::int32_t SafeParking::goal_cut_off_by_walls() {
  for (std::int32_t v : walled_) blocked_[v] = 1;
  reach(trial_fwd_, true);
  for (std::int32_t v : walled_) blocked_[v] = 0;
  for (std::size_t j = 0; j < goal_.size(); ++j) {
    if (parked_[j] || trial_fwd_[goal_[j]]) continue;
    if (std::find(walled_.begin(), walled_.end(), goal_[j]) == walled_.end()) {
      return static_cast<std::int32_t>(j);
    }
  }
  return -1;
}

bool SafeParking::statically_releasable(std::size_t i) {
  if (static_ver_[i] != version_) {
    static_ok_[i] = goals_stay_reachable(i);
    static_ver_[i] = version_;
  }
  return static_ok_[i] != 0;
}

// Robot i stands on its goal. It is released when, with its cell walled, (a) every robot it
// shuts in (cut off from ref_) stands on its own goal - those are released with it; (b) robots
// already in dead ends still reach their goals; (c) every other unreleased goal stays reachable.
bool SafeParking::try_release(std::size_t i) {
  ++release_tests_;
  std::vector<std::size_t> group{i};
  blocked_[goal_[i]] = 1;
  parked_[i] = 1;
  reach(trial_bwd_, false);
  bool ok = true;
  for (std::size_t j = 0; j < goal_.size() && ok; ++j) {
    if (parked_[j] || trial_bwd_[pos_[j]]) continue;
    if (bwd_[pos_[j]]) {  // (a) newly shut in
      ok = pos_[j] == goal_[j];
      if (ok) group.push_back(j);
    } else {  // (b)
      ok = path_exists(pos_[j], goal_[j]);
    }
  }
  if (ok) {  // (c), with the whole group walled
    for (std::size_t k = 1; k < group.size(); ++k) {
      blocked_[goal_[group[k]]] = 1;
      parked_[group[k]] = 1;
    }
    reach(trial_fwd_, true);
    for (std::size_t j = 0; j < goal_.size() && ok; ++j) ok = parked_[j] || trial_fwd_[goal_[j]];
  }
  if (!ok) {
    for (std::size_t k : group) {
      blocked_[goal_[k]] = 0;
      parked_[k] = 0;
    }
    return false;
  }
  commit_release(group);
  return true;
}

void SafeParking::commit_release(const std::vector<std::size_t>& group) {
  group_parks_ += group.size() > 1;
  parked_count_ += group.size();
  fwd_.swap(trial_fwd_);
  bwd_.swap(trial_bwd_);
  ++version_;
  for (std::size_t k : group) robot_at_[pos_[k]] = -1;
  label_pockets();
  count_pocket_loads();
}

// Robots on their goals are tested again when something was released since their last test,
// or every 4 steps (the robots they would shut in move).
void SafeParking::release_phase(std::int64_t t) {
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (parked_[i] || pos_[i] != goal_[i]) continue;
    if (checked_ver_[i] == version_ && t - checked_step_[i] < 4) continue;
    checked_ver_[i] = version_;
    checked_step_[i] = t;
    try_release(i);
  }
}

// Dead ends: cells that cannot reach ref_, grouped by (weak) adjacency.
void SafeParking::label_pockets() {
  const std::size_t cells = static_cast<std::size_t>(moves_->size());
  pocket_.assign(cells, -1);
  std::int32_t groups = 0;
  for (std::int32_t v = 0; v < moves_->size(); ++v) {
    if (bwd_[v] || blocked_[v] || pocket_[v] >= 0) continue;
    queue_.assign(1, v);
    pocket_[v] = groups;
    for (std::size_t h = 0; h < queue_.size(); ++h) {
      for (int dir = 0; dir < 2; ++dir) {
        for (std::int32_t u : dir ? moves_->in(queue_[h]) : moves_->out(queue_[h])) {
          if (bwd_[u] || blocked_[u] || pocket_[u] >= 0) continue;
          pocket_[u] = groups;
          queue_.push_back(u);
        }
      }
    }
    ++groups;
  }
  pocket_load_.assign(static_cast<std::size_t>(groups), 0);
}

void SafeParking::count_pocket_loads() {
  std::fill(pocket_load_.begin(), pocket_load_.end(), 0);
  for (std::size_t j = 0; j < goal_.size(); ++j) {
    if (!parked_[j] && pocket_[pos_[j]] >= 0) ++pocket_load_[pocket_[pos_[j]]];
  }
}

}  // namespace tracs::parking
