// One run: one planner (TRACS or a peer) on one instance, in a forked child, checked by the
// validator, turned into a RunRecord.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "bench_instance.hpp"
#include "plan_stats.hpp"
#include "run_record.hpp"
#include "tracs/solution.hpp"
#include "tracs_child.hpp"

namespace tracs::harness {

struct Planner {
  std::string name;     // "tracs" or the peer's name
  std::string command;  // peer command template; empty for TRACS
  bool is_tracs() const { return command.empty(); }
};

struct RunSettings {
  std::string protocol;
  std::filesystem::path out_dir;  // plans/ and logs/ go below it
  double time_limit_s = 600.0;    // {time_limit}; runs are killed a little after it
  bool keep_plans = false;
  TracsParams tracs;
  std::map<std::string, std::string> params;  // protocol parameters, copied into every row
};

struct RunResult {
  RunRecord record;
  std::optional<PlanStats> stats;  // per-cell counts, when the plan was readable
};

// The kill deadline for a run with this limit: the limit plus a grace of 10% (1..30 s), so a
// planner that honours its limit is not cut while writing its answer.
double kill_after_s(double time_limit_s);

RunResult run_planner(const Planner& planner, const BenchInstance& inst, Variant variant,
                      const RunSettings& settings);

}  // namespace tracs::harness
