#include "run_record.hpp"

#include <fmt/format.h>

namespace tracs::harness {

const std::vector<std::string>& record_columns() {
  static const std::vector<std::string> cols = {"protocol",
                                                "planner",
                                                "map",
                                                "scen",
                                                "n",
                                                "seed",
                                                "variant",
                                                "status",
                                                "solved",
                                                "valid",
                                                "violations",
                                                "success_rate",
                                                "robots_at_goal",
                                                "planning_ms",
                                                "graph_ms",
                                                "wall_ms",
                                                "makespan",
                                                "flowtime",
                                                "lower_bound",
                                                "cell_visits",
                                                "contention_events",
                                                "planner_contention_events",
                                                "peak_rss_mb",
                                                "time_limit_s",
                                                "message"};
  return cols;
}

namespace {
std::string opt_int(std::int64_t v) { return v < 0 ? std::string() : std::to_string(v); }
std::string num(double v) { return fmt::format("{:.3f}", v); }
}  // namespace

std::vector<std::string> record_fields(const RunRecord& r, const std::vector<std::string>& columns) {
  const std::map<std::string, std::string> fixed = {
      {"protocol", r.protocol},
      {"planner", r.planner},
      {"map", r.map},
      {"scen", r.scen},
      {"n", std::to_string(r.n)},
      {"seed", std::to_string(r.seed)},
      {"variant", r.variant},
      {"status", r.status},
      {"solved", r.solved ? "true" : "false"},
      {"valid", r.valid ? "true" : "false"},
      {"violations", std::to_string(r.violations)},
      {"success_rate", fmt::format("{:.4f}", r.success_rate)},
      {"robots_at_goal", opt_int(r.robots_at_goal)},
      {"planning_ms", num(r.planning_ms)},
      {"graph_ms", num(r.graph_ms)},
      {"wall_ms", num(r.wall_ms)},
      {"makespan", opt_int(r.makespan)},
      {"flowtime", opt_int(r.flowtime)},
      {"lower_bound", opt_int(r.lower_bound)},
      {"cell_visits", opt_int(r.cell_visits)},
      {"contention_events", opt_int(r.contention_events)},
      {"planner_contention_events", opt_int(r.planner_contention_events)},
      {"peak_rss_mb", fmt::format("{:.1f}", r.peak_rss_mb)},
      {"time_limit_s", num(r.time_limit_s)},
      {"message", r.message},
  };
  std::vector<std::string> out;
  out.reserve(columns.size());
  for (const auto& c : columns) {
    if (auto it = fixed.find(c); it != fixed.end()) {
      out.push_back(it->second);
    } else if (auto p = r.params.find(c); p != r.params.end()) {
      out.push_back(p->second);
    } else {
      out.push_back("");
    }
  }
  return out;
}

}  // namespace tracs::harness
