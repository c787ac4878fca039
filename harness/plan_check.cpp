#include "plan_check.hpp"

#include <fmt/format.h>

#include <exception>

#include "tracs/input_error.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/validator.hpp"

namespace tracs::harness {

PlanCheck check_plan_file(const Grid& grid, const Instance& inst, const std::filesystem::path& plan_file,
                          Variant variant) {
  PlanCheck c;
  SolutionFile file;
  try {
    file = read_solution(plan_file, grid);
  } catch (const std::exception& e) {
    c.error = e.what();
    return c;
  }
  c.readable = true;
  Solution& sol = file.solution;
  sol.variant = variant;  // judged under the variant the run was for, whatever the file says
  c.stats = plan_stats(grid, inst, sol);
  ValidationReport rep = validate_solution(grid, inst, sol);
  if (!rep.valid) {
    // Count them all (the first pass stops at 10) so the row says how broken the plan is.
    ValidationOptions all;
    all.max_violations = 0;
    rep = validate_solution(grid, inst, sol, all);
  }
  c.valid = rep.valid;
  c.violations = static_cast<std::int64_t>(rep.violations.size());
  c.soc = rep.soc;
  c.makespan = rep.makespan;
  c.only_goal_violations = !rep.valid && !rep.violations.empty();
  for (const auto& v : rep.violations) {
    c.only_goal_violations = c.only_goal_violations && v.kind == ViolationKind::kWrongGoal;
  }
  if (!rep.valid && !rep.violations.empty()) {
    c.error =
        fmt::format("{} violation(s), first: {}", rep.violations.size(), rep.violations.front().describe());
  }
  return c;
}

}  // namespace tracs::harness
