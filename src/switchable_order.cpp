// The switchable visit order (switchable_order.hpp).
#include "switchable_order.hpp"

#include <algorithm>

namespace tracs::replay_detail {

SwitchableOrder::SwitchableOrder(const Visits& vs, std::vector<std::int32_t> pred,
                                 const std::vector<std::int32_t>& at)
    : vs_(vs),
      at_(at),
      prev_(std::move(pred)),
      next_(prev_.size(), -1),
      mark_(prev_.size(), 0),
      pending_(prev_.size(), 0),
      ring_of_(prev_.size(), -1) {
  for (std::size_t v = 0; v < prev_.size(); ++v) {
    if (prev_[v] >= 0) next_[static_cast<std::size_t>(prev_[v])] = static_cast<std::int32_t>(v);
  }
  find_rings();
}

bool SwitchableOrder::advance() {
  if (!built_) {
    built_ = true;
    ordered_ = topological_order();
  }
  return ordered_;
}

std::size_t SwitchableOrder::try_switch(std::int32_t p, std::int32_t w, std::size_t budget,
                                        std::size_t& checks) {
  if (!ordered_) return 0;
  switched_.clear();
  roots_.clear();
  for (std::int32_t a = p, b = w;; ++a, ++b) {
    if (a > p && (vs_.last_of_robot(a - 1) || vs_.last_of_robot(b - 1))) break;
    if (vs_.cells[a] != vs_.cells[b] || next_[a] != b) break;
    if (vs_.last_of_robot(b)) break;  // b parks there: nothing may come after it
    roots_.insert(roots_.end(), {a, b});
    if (next_[b] >= 0) roots_.push_back(next_[b]);
    swap_adjacent(a, b);
    switched_.emplace_back(a, b);
  }
  if (switched_.empty()) return 0;
  ++checks;
  const bool keeps_rings =
      std::none_of(roots_.begin(), roots_.end(), [&](std::int32_t r) { return in_open_ring(r); });
  if (!keeps_rings || !insert_waits(budget)) {
    for (auto it = switched_.rbegin(); it != switched_.rend(); ++it) swap_adjacent(it->second, it->first);
    return 0;
  }
  return switched_.size();
}

// a just before b in their cell's list -> b just before a.
void SwitchableOrder::swap_adjacent(std::int32_t a, std::int32_t b) {
  const std::int32_t before = prev_[a], after = next_[b];
  if (before >= 0) next_[before] = b;
  prev_[b] = before;
  next_[b] = a;
  prev_[a] = b;
  next_[a] = after;
  if (after >= 0) prev_[after] = a;
}

// Events that wait for y: y + 1, and the next visitor of the cell y leaves. Left out (-1): a
// wait not yet inserted into the order, and a ring's own waits.
std::int32_t SwitchableOrder::successor(std::int32_t y, int k) const {
  if (k == 0) return vs_.last_of_robot(y) ? -1 : y + 1;
  if (y == vs_.first[vs_.robot[y]]) return -1;
  const std::int32_t z = next_[y - 1];
  if (z < 0 || pending_[z] || (ring_of_[z] >= 0 && ring_of_[z] == ring_of_[y])) return -1;
  return z;
}

// Events that z waits for: z - 1, and the previous visitor's next event; left out as above.
std::int32_t SwitchableOrder::predecessor(std::int32_t z, int k) const {
  if (k == 0) return z == vs_.first[vs_.robot[z]] ? -1 : z - 1;
  const std::int32_t p = prev_[z];
  if (p < 0 || pending_[z] || vs_.last_of_robot(p)) return -1;
  if (ring_of_[z] >= 0 && ring_of_[z] == ring_of_[p + 1]) return -1;
  return p + 1;
}

// Each event's same-step wait leads to at most one other event: rings are the cycles of that map.
void SwitchableOrder::find_rings() {
  const std::size_t n = prev_.size();
  const auto same_step = [&](std::int32_t z) -> std::int32_t {
    const std::int32_t y = predecessor(z, 1);
    return y >= 0 && vs_.entered[y] == vs_.entered[z] ? y : -1;
  };
  std::vector<std::int32_t> seen(n, -1);  // the walk that reached the event first
  for (std::size_t s = 0; s < n; ++s) {
    auto z = static_cast<std::int32_t>(s);
    while (z >= 0 && seen[z] < 0) {
      seen[z] = static_cast<std::int32_t>(s);
      z = same_step(z);
    }
    if (z < 0 || seen[z] != static_cast<std::int32_t>(s)) continue;
    auto& ring = rings_.emplace_back();  // z lies on a cycle this walk found
    for (std::int32_t y = z;;) {
      ring.push_back(y);
      y = same_step(y);
      if (y == z) break;
    }
  }
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    for (const std::int32_t v : rings_[k]) ring_of_[v] = static_cast<std::int32_t>(k);
  }
}

// Kahn's algorithm over the units not replayed (an event, or an open ring as one); false when
// their waits have a cycle.
bool SwitchableOrder::topological_order() {
  const std::size_t n = prev_.size();
  std::vector<std::int32_t> waits(n, 0), ready;
  std::size_t open = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const auto z = static_cast<std::int32_t>(v);
    if (done(z)) continue;
    const std::int32_t u = unit(z);
    open += u == z;
    for (int k = 0; k < 2; ++k) {
      const std::int32_t y = predecessor(z, k);
      waits[u] += y >= 0 && !done(y);
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    const auto z = static_cast<std::int32_t>(v);
    if (!done(z) && unit(z) == z && waits[v] == 0) ready.push_back(z);
  }
  ord_.assign(n, 0);
  std::int32_t next = 0;
  for (std::size_t head = 0; head < ready.size(); ++head) {
    const std::int32_t y = ready[head];
    ord_[y] = next++;
    each_next(y, [&](std::int32_t z) {
      if (!done(z) && --waits[z] == 0) ready.push_back(z);
    });
  }
  return static_cast<std::size_t>(next) == open;
}

// The switches changed the cell waits of roots_: insert each into the order in turn; on
// failure every place goes back.
bool SwitchableOrder::insert_waits(std::size_t budget) {
  log_.clear();
  for (const std::int32_t r : roots_) pending_[r] = 1;
  std::size_t visited = 0;
  bool ok = true;
  for (const std::int32_t r : roots_) {
    if (!pending_[r]) continue;  // a root named twice
    pending_[r] = 0;
    if (!ok || done(r) || prev_[r] < 0) continue;
    if (vs_.last_of_robot(prev_[r])) {
      ok = false;  // r would wait for a robot that never leaves
      continue;
    }
    const std::int32_t x = prev_[r] + 1;
    ok = done(x) || insert_wait(x, r, budget, visited);
  }
  if (!ok) {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) ord_[it->first] = it->second;
  }
  return ok;
}

// The wait x -> z (z after x) between their units: false on a cycle or past the budget.
bool SwitchableOrder::insert_wait(std::int32_t x, std::int32_t z, std::size_t budget, std::size_t& visited) {
  x = unit(x);
  z = unit(z);
  if (x == z) return false;
  const std::int32_t lb = ord_[z], ub = ord_[x];
  if (ub < lb) return true;
  stamp_ += 2;
  // Units after z up to x's place (reaching x is a cycle), then units before x down to z's.
  if (!collect<true>(
          z, stamp_, budget, visited, ahead_, [&](std::int32_t v) { return ord_[v] <= ub; }, x) ||
      !collect<false>(
          x, stamp_ + 1, budget, visited, behind_, [&](std::int32_t v) { return ord_[v] >= lb; }, -1))
    return false;
  // Those before x take the lowest of the places both sets held, in their order; then the rest.
  place(behind_, behind_placed_);
  place(ahead_, ahead_placed_);
  places_.clear();
  for (std::size_t i = 0, j = 0; i < behind_placed_.size() || j < ahead_placed_.size();) {
    const bool left = j == ahead_placed_.size() ||
                      (i < behind_placed_.size() && behind_placed_[i].first < ahead_placed_[j].first);
    places_.push_back(left ? behind_placed_[i++].first : ahead_placed_[j++].first);
  }
  std::size_t k = 0;
  for (const auto* set : {&behind_placed_, &ahead_placed_}) {
    for (const auto& [old, v] : *set) {
      log_.emplace_back(v, old);
      ord_[v] = places_[k++];
    }
  }
  return true;
}

void SwitchableOrder::place(std::vector<std::int32_t>& set,
                            std::vector<std::pair<std::int32_t, std::int32_t>>& out) const {
  out.clear();
  for (const std::int32_t v : set) out.emplace_back(ord_[v], v);
  std::sort(out.begin(), out.end());
}

// Breadth first from unit `from` along the waits (Forward) or against them, over units not
// replayed that `within` admits; false when it meets `stop` or passes the budget.
template <bool Forward, class Within>
bool SwitchableOrder::collect(std::int32_t from, std::uint32_t stamp, std::size_t budget,
                              std::size_t& visited, std::vector<std::int32_t>& out, Within within,
                              std::int32_t stop) {
  out.assign(1, from);
  mark_[from] = stamp;
  bool ok = true;
  const auto visit = [&](std::int32_t z) {
    if (!ok || done(z) || mark_[z] == stamp || !within(z)) return;
    if (z == stop || ++visited > budget) {
      ok = false;
      return;
    }
    mark_[z] = stamp;
    out.push_back(z);
  };
  for (std::size_t head = 0; head < out.size() && ok; ++head) {
    if constexpr (Forward) {
      each_next(out[head], visit);
    } else {
      each_prev(out[head], visit);
    }
  }
  return ok;
}

}  // namespace tracs::replay_detail
