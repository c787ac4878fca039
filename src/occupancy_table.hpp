// Who stands where and when, for replanning a few robots against a plan (plan_improvement.hpp):
// per cell, the steps each robot stays on it, sorted by step. Under `stay` a robot's last cell
// is held for good.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace tracs::improve_detail {

inline constexpr std::int32_t kForever = std::numeric_limits<std::int32_t>::max();

// path[t]: a robot's dense cell (MoveTable id) at step t; it stays on path.back() afterwards.
using DensePath = std::vector<std::int32_t>;

class OccupancyTable {
 public:
  explicit OccupancyTable(std::int32_t cells) : at_(static_cast<std::size_t>(cells)) {}

  void add(std::int32_t robot, const DensePath& path);
  void remove(std::int32_t robot, const DensePath& path);
  // The robot on cell v at step t, -1 when it is free.
  std::int32_t occupant(std::int32_t v, std::int32_t t) const;
  // True when a robot could follow `path` (and stay on its last cell) with no vertex or swap
  // conflict against the table.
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

 private:
  template <class F>
  static void for_each_stay(const DensePath& path, F f);
  std::vector<std::vector<Stay>> at_;
};

}  // namespace tracs::improve_detail
