// Reservations of safe parking (parking_pibt.hpp). A robot on its goal cannot be released while
// others are in its shadow (the cells its parked goal would cut off from ref_), and in a one-way
// aisle those others are usually behind it and must pass through its cell: it is pushed off and
// drives a loop back, and the next robot entering the aisle repeats this. So a robot about to
// park reserves its shadow: nobody else enters it, and whoever is inside drains out.
#include <algorithm>

#include "parking_state.hpp"

namespace tracs::parking {

// Kept as it was while reserved: the reservation is released over the same cells.
const std::vector<std::int32_t>& SafeParking::shadow_of(std::size_t i) {
  if (shadow_ver_[i] != version_ && !claimed_[i]) {
    blocked_[goal_[i]] = 1;
    reach(trial_bwd_, false);
    blocked_[goal_[i]] = 0;
    auto& w = shadow_[i];
    w.clear();
    for (std::int32_t v = 0; v < moves_->size(); ++v) {
      if (bwd_[v] && !trial_bwd_[v] && v != goal_[i]) w.push_back(v);
    }
    shadow_ver_[i] = version_;
  }
  return shadow_[i];
}

// On its goal, or close to it with its next greedy step entering its shadow from outside.
bool SafeParking::wants_claim(std::size_t i) {
  const std::int32_t v = pos_[i];
  if (v == goal_[i]) return true;
  const std::uint32_t dv = cost(i, v);
  if (dv > static_cast<std::uint32_t>(opt_.claim_radius)) return false;
  std::int32_t best = -1;
  std::uint32_t best_d = dv;
  for (std::int32_t u : moves_->out(v)) {
    if (blocked_[u]) continue;
    const std::uint32_t du = dist_.get(i, u);
    if (du < best_d) {
      best_d = du;
      best = u;
    }
  }
  if (best < 0) return false;
  const auto& w = shadow_of(i);
  return std::binary_search(w.begin(), w.end(), best) && !std::binary_search(w.begin(), w.end(), v);
}

// A reservation is worth holding only if it can end in a release: with goal i walled, and with
// the robots already standing on their goals inside the shadow walled too (they would park with
// it), every other unreleased goal must stay reachable. Otherwise the reservation keeps out the
// very robots that must park first, and is taken again each time it expires (warehouse-10-20
// N=1000: a row shut for 1,700+ steps).
bool SafeParking::claim_can_release(std::size_t i, const std::vector<std::int32_t>& w) {
  walled_.assign(1, goal_[i]);
  for (std::int32_t v : w) {
    const std::int32_t j = robot_at_[v];
    if (j >= 0 && pos_[j] == goal_[j]) walled_.push_back(v);
  }
  return goal_cut_off_by_walls() < 0;
}

void SafeParking::unclaim(std::size_t i) {
  for (std::int32_t v : shadow_[i]) {
    if (claim_owner_[v] == static_cast<std::int32_t>(i)) claim_owner_[v] = -1;
  }
  claimed_[i] = 0;
}

// A reservation ends when its robot parks, after 8 x claim_radius steps, or when a release
// elsewhere made its robot unreleasable; a robot reserves only a shadow nobody else holds and
// only when the reservation can end in its release.
void SafeParking::update_claims(std::int64_t t) {
  const std::int64_t expiry = 8LL * opt_.claim_radius;
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (!claimed_[i]) continue;
    if (parked_[i] || t - claim_step_[i] > expiry ||
        (shadow_ver_[i] != version_ && !statically_releasable(i))) {
      unclaim(i);
    }
  }
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (parked_[i] || claimed_[i] || !wants_claim(i) || !statically_releasable(i)) continue;
    const auto& w = shadow_of(i);
    if (w.empty() || w.size() > opt_.max_shadow) continue;
    if (std::any_of(w.begin(), w.end(), [&](std::int32_t v) { return claim_owner_[v] >= 0; })) continue;
    if (!claim_can_release(i, w)) continue;
    for (std::int32_t v : w) claim_owner_[v] = static_cast<std::int32_t>(i);
    claimed_[i] = 1;
    claim_step_[i] = t;
  }
}

}  // namespace tracs::parking
