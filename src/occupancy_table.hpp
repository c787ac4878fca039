// Who stands where and when, for replanning a few robots against a plan (plan_improvement.hpp):
// per cell, the steps each robot stays on it, sorted by step. Under `stay` a robot's last cell
// is held for good; under `vanish` the robot leaves the floor after its last step.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace tracs::improve_detail {

inline constexpr std::int32_t kForever = std::numeric_limits<std::int32_t>::max();

// path[t]: a robot's dense cell (MoveTable id) at step t; it stays on path.back() afterwards
// (`stay`), or is gone (`vanish`).
using DensePath = std::vector<std::int32_t>;

class OccupancyTable {
 public:
  explicit OccupancyTable(std::int32_t cells, bool vanish = false)
      : at_(static_cast<std::size_t>(cells)), vanish_(vanish) {}

  void add(std::int32_t robot, const DensePath& path);
  // Every robot's path at once (robot i: paths[i]) in place of what the table held: the same
  // table as adding them one by one, without shifting each cell's stays on every insert.
  void assign(const std::vector<DensePath>& paths);
  void remove(std::int32_t robot, const DensePath& path);
  // The robot on cell v at step t, -1 when it is free.
  std::int32_t occupant(std::int32_t v, std::int32_t t) const;
  // True when a robot could follow `path` (and, under `stay`, stay on its last cell) with no
  // vertex or swap conflict against the table.
  bool fits(const DensePath& path) const;
  // The first step from which nobody ever stands on v again (kForever when a robot parks there).
  std::int32_t free_from(std::int32_t v) const {
    const auto& s = at_[static_cast<std::size_t>(v)];
    if (s.empty()) return 0;
    return s.back().last == kForever ? kForever : s.back().last + 1;
  }
  // Every stay on cell v, by step.
  struct Stay {
    std::int32_t first, last, robot;  // steps first..last (kForever: parked)
  };
  const std::vector<Stay>& stays(std::int32_t v) const { return at_[static_cast<std::size_t>(v)]; }
  // The index of the first stay on v that begins after step t (stays(v).size() when none).
  // Branch-free: the searches' steps fall anywhere among a cell's stays, so a branching binary
  // search mispredicts about every other probe (a quarter of SIPP's time went there).
  std::size_t first_after(std::int32_t v, std::int32_t t) const {
    const auto& s = at_[static_cast<std::size_t>(v)];
    std::size_t n = s.size();
    if (n == 0) return 0;
    const Stay* base = s.data();
    while (n > 1) {
      const std::size_t half = n / 2;
      base = base[half].first <= t ? base + half : base;
      n -= half;
    }
    return static_cast<std::size_t>(base - s.data()) + (base->first <= t ? 1 : 0);
  }
  // The same, trying `hint` (an earlier answer on v) first and updating it.
  std::size_t first_after(std::int32_t v, std::int32_t t, std::uint32_t& hint) const {
    const auto& s = at_[static_cast<std::size_t>(v)];
    const std::size_t k = std::min<std::size_t>(hint, s.size());
    if ((k == 0 || s[k - 1].first <= t) && (k == s.size() || s[k].first > t)) return k;
    if (k < s.size() && s[k].first <= t && (k + 1 == s.size() || s[k + 1].first > t)) {
      hint = static_cast<std::uint32_t>(k + 1);  // one stay further on
      return k + 1;
    }
    const std::size_t found = first_after(v, t);
    hint = static_cast<std::uint32_t>(found);
    return found;
  }

 private:
  template <class F>
  void for_each_stay(const DensePath& path, F f) const;
  std::vector<std::vector<Stay>> at_;
  bool vanish_;
};

}  // namespace tracs::improve_detail
