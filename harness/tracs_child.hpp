// TRACS as a benchmark planner: the body of the forked child that builds the routing graph,
// plans, writes the plan file and reports its own timings back as JSON through the pipe.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/planner.hpp"
#include "tracs/solution.hpp"

namespace tracs::harness {

// The TRACS settings of a benchmark: the planner's own options (variant and time limit are
// set per run). Every option is a runs.csv column, "tracs.<name>".
struct TracsParams {
  PlanOptions options;
};
std::map<std::string, std::string> tracs_param_columns(const TracsParams& p);

struct TracsChildReport {
  std::string status;   // the planner's own PlanStatus name, e.g. "solved"
  std::string message;  // its failure reason, if any
  double planning_ms = 0.0;
  double graph_ms = 0.0;
  std::int64_t scheduler_holds = -1;  // the scheduler's own count (metrics.scheduler.contention_events)
};

// Runs in the child. Writes the plan (text for stay, JSON for vanish) to plan_file when the
// planner produced one and returns the report as JSON.
std::string tracs_child_main(const Grid& grid, const Instance& inst, Variant variant,
                             const TracsParams& params, double time_limit_s,
                             const std::filesystem::path& plan_file);

// Parses what tracs_child_main returned; a garbled report gives status "error".
TracsChildReport parse_tracs_child_output(const std::string& json);

}  // namespace tracs::harness
