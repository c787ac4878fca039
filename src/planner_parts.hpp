// Small pieces shared by solve() (planner.cpp) and its staging attempt (planner_staging.cpp).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs::plan_detail {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Finish steps read off paths: stay, the last arrival on the goal; vanish, the step on it; -1
// for a robot whose path ends elsewhere. Returns how many those are.
inline std::size_t read_finish(const Instance& inst, Variant variant,
                               const std::vector<std::vector<Cell>>& paths,
                               std::vector<std::int64_t>& finish) {
  finish.assign(inst.size(), -1);
  std::size_t left = 0;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const auto& p = paths[i];
    if (p.empty() || p.back() != inst.goals[i]) {
      ++left;
      continue;
    }
    auto t = static_cast<std::int64_t>(p.size()) - 1;
    if (variant == Variant::kStay) {
      while (t > 0 && p[static_cast<std::size_t>(t) - 1] == inst.goals[i]) --t;
    }
    finish[i] = t;
  }
  return left;
}

}  // namespace tracs::plan_detail
