#include "plan_check.hpp"

#include <stdexcept>

namespace tracs::harness {

// TEMPORARY until the validator and solution reader (foundation branch) are merged.
PlanCheck check_plan_file(const Grid& grid, const Instance& inst,
                          const std::filesystem::path& plan_file, Variant variant) {
  (void)grid, (void)inst, (void)plan_file, (void)variant;
  PlanCheck c;
  c.error = "validator not merged yet";
  return c;
}

}  // namespace tracs::harness
