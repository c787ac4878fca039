// One benchmark run as it appears in runs.csv: the instance, the planner, what happened and
// every metric of SPEC §2. TRACS and peer planners fill the same record.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tracs::harness {

struct RunRecord {
  std::string protocol;
  std::string planner;
  std::string map;   // map label (a preset name or a file stem)
  std::string scen;  // scen label (a file stem, or "random" for seeded instances)
  std::int64_t n = 0;
  std::uint64_t seed = 0;
  std::string variant;  // stay | vanish
  // ok | partial (collision-free, some robots off their goals: invalid) | invalid | timeout |
  // crashed | no_output | unreadable | error
  std::string status;
  bool solved = false;  // valid and every robot at its goal
  bool valid = false;   // the validator accepted the plan
  std::int64_t violations = 0;
  double success_rate = 0.0;         // 0 whenever !valid
  std::int64_t robots_at_goal = -1;  // robots whose path ends on their goal, valid or not
  double planning_ms = 0.0;          // TRACS: solve() time; peers: wall time of the command
  double graph_ms = 0.0;             // TRACS only: routing-graph construction
  double wall_ms = 0.0;              // fork to reap, for everyone
  std::int64_t makespan = -1;
  std::int64_t flowtime = -1;
  std::int64_t lower_bound = -1;
  std::int64_t cell_visits = -1;
  std::int64_t contention_events = -1;          // held events read from the plan (plan_stats)
  std::int64_t planner_contention_events = -1;  // the planner's own count, when it reports one
  double peak_rss_mb = 0.0;
  double time_limit_s = 0.0;
  std::string message;  // why a run failed, briefly
  // Protocol and planner parameters, one CSV column each (same keys on every row).
  std::map<std::string, std::string> params;
};

// Column names of the fixed fields, in CSV order; parameter columns follow.
const std::vector<std::string>& record_columns();
// The CSV fields for `columns` (record_columns() + parameter keys); absent parameters are empty.
std::vector<std::string> record_fields(const RunRecord& r, const std::vector<std::string>& columns);

}  // namespace tracs::harness
