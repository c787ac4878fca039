#include "tracs/pibt.hpp"

#include <algorithm>
#include <array>

#include "pibt_rank.hpp"
#include "pibt_swap.hpp"

namespace tracs {
namespace {
constexpr std::uint32_t kDemanded = GoalDistances::kUnreachable - 1;
}  // namespace

Pibt::Pibt(const MoveTable& moves, GoalDistances& dist, std::vector<std::int32_t> goals, Variant variant,
           std::uint64_t seed, bool swap)
    : moves_(&moves),
      dist_(&dist),
      goals_(std::move(goals)),
      variant_(variant),
      swap_(swap),
      rng_(seed),
      occ_now_(static_cast<std::size_t>(moves.size()), -1),
      occ_next_(static_cast<std::size_t>(moves.size()), -1),
      now_(goals_.size(), -1),
      next_(goals_.size(), -1),
      tie_(static_cast<std::size_t>(moves.size())),
      demand_(static_cast<std::size_t>(moves.size()), 0),
      way_(goals_.size()),
      way_from_(goals_.size(), -1),
      counted_from_(goals_.size(), 0),
      counted_at_(goals_.size(), kNotCounted) {
  for (double& t : tie_) t = rng_.uniform();
}

void Pibt::clear() {
  for (std::int32_t v : touched_) occ_now_[v] = occ_next_[v] = -1;
  touched_.clear();
}

bool Pibt::step(std::span<const std::int32_t> from,
                std::span<const std::pair<std::int32_t, std::int32_t>> fixed,
                std::span<const std::int32_t> order, Config& to) {
  clear();
  const std::size_t n = goals_.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t v = from[i];
    // A vanish robot on its goal leaves the floor: it holds no cell from now on.
    if (v != kGone && variant_ == Variant::kVanish && v == goals_[i]) v = kGone;
    now_[i] = v;
    next_[i] = v == kGone ? kGone : -1;
    if (v == kGone) continue;
    occ_now_[v] = static_cast<std::int32_t>(i);
    touched_.push_back(v);
  }
  if (variant_ == Variant::kStay) mark_demand();
  for (const auto& [i, u] : fixed) {
    if (now_[i] == kGone) continue;
    if (occ_next_[u] >= 0) return false;  // vertex conflict between two pins
    const std::int32_t k = occ_now_[u];
    if (k >= 0 && k != i && next_[k] == now_[i]) return false;  // swap between two pins
    next_[i] = u;
    occ_next_[u] = i;
    touched_.push_back(u);
  }
  for (std::int32_t i : order) {
    if (next_[i] == -1 && !push(i)) return false;
  }
  to.assign(next_.begin(), next_.end());
  return true;
}

// Every robot off its goal follows its distances greedily to the goal; the cells passed (not
// the goal itself) are in demand this step.
void Pibt::mark_demand() {
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const std::int32_t v = now_[i];
    if (v == counted_at_[i]) continue;  // counted for this cell already
    counted_at_[i] = v;
    const auto& way = way_[i];
    if (v == kGone || v == goals_[i]) {
      count_from(i, way.size());
      continue;
    }
    if (v == way_from_[i]) {
      count_from(i, 0);
      continue;
    }
    // Where v is on the way: mostly where the robot was last step, or one cell on.
    const std::size_t last = counted_from_[i];
    if (last >= 1 && last - 1 < way.size() && way[last - 1] == v) continue;
    if (last < way.size() && way[last] == v) {
      count_from(i, last + 1);
      continue;
    }
    // Elsewhere: distances fall strictly along the way, so v's place is found by them.
    const std::uint32_t d = dist_->get(i, v);
    const auto at =
        std::partition_point(way.begin(), way.end(), [&](std::int32_t u) { return dist_->get(i, u) > d; });
    if (at == way.end() || *at != v) {
      trace_way(i, v);
    } else {
      count_from(i, static_cast<std::size_t>(at - way.begin()) + 1);
    }
  }
}

void Pibt::count_from(std::size_t i, std::size_t k) {
  const auto& way = way_[i];
  std::size_t& from = counted_from_[i];
  for (; from < k; ++from) --demand_[way[from]];
  for (; from > k; --from) ++demand_[way[from - 1]];
}

// Bounded: each hop lowers the distance; a penalty-weighted hop lowers it by more than 1.
void Pibt::trace_way(std::size_t i, std::int32_t v) {
  auto& way = way_[i];
  count_from(i, way.size());  // the old way no longer counts
  way.clear();
  way_from_[i] = v;
  std::uint32_t d = dist_->get(i, v);
  for (std::size_t hop = 0; d != 0 && d != GoalDistances::kUnreachable && hop < demand_.size(); ++hop) {
    std::int32_t best = -1;
    std::uint32_t best_d = d;
    for (std::int32_t u : moves_->out(v)) {
      const std::uint32_t du = dist_->get(i, u);
      if (du < best_d) {
        best_d = du;
        best = u;
      }
    }
    if (best < 0 || best == goals_[i]) break;
    way.push_back(best);
    v = best;
    d = best_d;
  }
  counted_from_[i] = way.size();
  count_from(i, 0);
}

bool Pibt::push(std::int32_t i) {
  const std::int32_t v = now_[i];
  if (v == goals_[i] && occ_next_[v] < 0) {  // on its goal and nobody wants it: stay
    next_[i] = v;
    occ_next_[v] = i;
    touched_.push_back(v);
    return true;
  }
  Candidates cand;
  for (std::int32_t u : moves_->out(v)) cand.cell[cand.count++] = u;
  cand.cell[cand.count++] = v;
  for (std::size_t c = 0; c < cand.count; ++c) {
    cand.cost[c] = dist_->get(static_cast<std::size_t>(i), cand.cell[c]);
    // Onto a goal someone still has to pass: only when pushed (after staying, in the order) -
    // unless that someone is behind us, when waiting would only block it.
    const std::int32_t u = cand.cell[c];
    if (u == goals_[i] && u != v && demand_[u] > 0 && demand_[v] == 0) cand.cost[c] = kDemanded;
  }
  std::array<std::size_t, 5> idx = rank_candidates(cand, occ_now_, tie_);
  const auto dist = [this](std::int32_t r, std::int32_t c) {
    return dist_->get(static_cast<std::size_t>(r), c);
  };
  const std::int32_t pull =
      swap_ ? SwapRule(*moves_, occ_now_, goals_, next_, dist).partner(i, v, cand.cell[idx[0]]) : -1;
  if (pull >= 0) std::reverse(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(cand.count));
  // After i's first choice succeeded: the robot it pulls takes i's cell.
  const auto pull_in = [&](std::size_t c) {
    if (c != 0 || pull < 0 || next_[pull] != -1 || occ_next_[v] >= 0) return;
    next_[pull] = v;
    occ_next_[v] = pull;
    touched_.push_back(v);
  };
  for (std::size_t c = 0; c < cand.count; ++c) {
    const std::int32_t u = cand.cell[idx[c]];
    if (cand.cost[idx[c]] == GoalDistances::kUnreachable) continue;
    if (occ_next_[u] >= 0) continue;
    const std::int32_t j = occ_now_[u];
    if (j >= 0 && next_[j] == v) continue;  // would swap with j
    next_[i] = u;
    occ_next_[u] = i;
    touched_.push_back(u);
    if (j >= 0 && u != v && next_[j] == -1 && !push(j)) continue;  // j could not make way
    pull_in(c);
    return true;
  }
  // Nowhere to go: stay (a robot that pushed us will try its next choice).
  next_[i] = v;
  occ_next_[v] = i;
  touched_.push_back(v);
  return false;
}

}  // namespace tracs
