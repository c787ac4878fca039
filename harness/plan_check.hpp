// Reads a plan file written by any planner and checks it with the independent validator
// (SPEC §4): the harness trusts no planner's own claim of validity, TRACS's included.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "plan_stats.hpp"
#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs::harness {

struct PlanCheck {
  bool readable = false;
  std::string error;  // why the file could not be read, or the first violation
  bool valid = false;
  std::int64_t violations = 0;
  // Invalid only because robots end off their goals (collision-free otherwise): a partial
  // plan, like PIBT's when it runs out of steps. Still invalid, still success rate 0.
  bool only_goal_violations = false;
  std::int64_t soc = -1;
  std::int64_t makespan = -1;
  PlanStats stats;  // filled whenever the file was readable
};

// Text format (lacam3) for stay, JSON for vanish.
PlanCheck check_plan_file(const Grid& grid, const Instance& inst, const std::filesystem::path& plan_file,
                          Variant variant);

}  // namespace tracs::harness
