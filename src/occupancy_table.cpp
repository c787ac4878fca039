// The occupancy table of plan improvement (occupancy_table.hpp).
#include "occupancy_table.hpp"

#include <algorithm>

namespace tracs::improve_detail {

template <class F>
void OccupancyTable::for_each_stay(const DensePath& path, F f) const {
  const auto n = static_cast<std::int32_t>(path.size());
  for (std::int32_t t = 0; t < n;) {
    std::int32_t u = t;
    while (u + 1 < n && path[static_cast<std::size_t>(u) + 1] == path[static_cast<std::size_t>(t)]) ++u;
    f(path[static_cast<std::size_t>(t)], t, u + 1 == n && !vanish_ ? kForever : u);
    t = u + 1;
  }
}

void OccupancyTable::add(std::int32_t robot, const DensePath& path) {
  for_each_stay(path, [&](std::int32_t v, std::int32_t first, std::int32_t last) {
    auto& s = at_[static_cast<std::size_t>(v)];
    const auto pos = std::upper_bound(s.begin(), s.end(), first,
                                      [](std::int32_t t, const Stay& x) { return t < x.first; });
    s.insert(pos, Stay{first, last, robot});
  });
}

void OccupancyTable::assign(const std::vector<DensePath>& paths) {
  std::vector<std::uint32_t> count(at_.size(), 0);
  for (const DensePath& p : paths) {
    for_each_stay(p,
                  [&](std::int32_t v, std::int32_t, std::int32_t) { ++count[static_cast<std::size_t>(v)]; });
  }
  for (std::size_t v = 0; v < at_.size(); ++v) {
    at_[v].clear();
    at_[v].reserve(count[v]);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for_each_stay(paths[i], [&](std::int32_t v, std::int32_t first, std::int32_t last) {
      at_[static_cast<std::size_t>(v)].push_back(Stay{first, last, static_cast<std::int32_t>(i)});
    });
  }
  // Stays that begin on the same step in robot order, as add() leaves them (they were pushed
  // in robot order, and one robot begins at most one stay on a cell at a step).
  const auto before = [](const Stay& a, const Stay& b) {
    return a.first != b.first ? a.first < b.first : a.robot < b.robot;
  };
  for (auto& s : at_) {
    if (!std::is_sorted(s.begin(), s.end(), before)) std::sort(s.begin(), s.end(), before);
  }
}

void OccupancyTable::remove(std::int32_t robot, const DensePath& path) {
  for_each_stay(path, [&](std::int32_t v, std::int32_t first, std::int32_t) {
    auto& s = at_[static_cast<std::size_t>(v)];
    auto it = std::lower_bound(s.begin(), s.end(), first,
                               [](const Stay& x, std::int32_t t) { return x.first < t; });
    while (it != s.end() && it->first == first && it->robot != robot) ++it;
    if (it != s.end() && it->robot == robot) s.erase(it);
  });
}

std::int32_t OccupancyTable::occupant(std::int32_t v, std::int32_t t) const {
  const std::size_t k = first_after(v, t);
  if (k == 0) return -1;
  const Stay& s = at_[static_cast<std::size_t>(v)][k - 1];
  return s.last >= t ? s.robot : -1;
}

bool OccupancyTable::fits(const DensePath& path) const {
  const auto n = static_cast<std::int32_t>(path.size());
  if (n == 0 || (!vanish_ && free_from(path.back()) > n - 1)) return false;
  for (std::int32_t t = 0; t < n; ++t) {
    const std::int32_t v = path[static_cast<std::size_t>(t)];
    if (occupant(v, t) >= 0) return false;
    if (t > 0 && path[static_cast<std::size_t>(t) - 1] != v) {
      const std::int32_t o = occupant(v, t - 1);  // a swap: o goes the other way
      if (o >= 0 && occupant(path[static_cast<std::size_t>(t) - 1], t) == o) return false;
    }
  }
  return true;
}

}  // namespace tracs::improve_detail
