#include "tracs_child.hpp"

#include <nlohmann/json.hpp>

#include "tracs/atomic_file.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/solution_io.hpp"

namespace tracs::harness {

namespace {

// Flattens {"router":{"k":4}} to {"tracs.router.k": "4"}.
void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), prefix + "." + it.key(), out);
  } else {
    out[prefix] = j.is_string() ? j.get<std::string>() : j.dump();
  }
}

}  // namespace

std::map<std::string, std::string> tracs_param_columns(const TracsParams& p) {
  std::map<std::string, std::string> out;
  nlohmann::json j = options_to_json(p.options);
  // Set per run and already columns of their own.
  j.erase("variant");
  j.erase("time_limit_s");
  flatten(j, "tracs", out);
  return out;
}

std::string tracs_child_main(const Grid& grid, const Instance& inst, Variant variant,
                             const TracsParams& params, double time_limit_s,
                             const std::filesystem::path& plan_file) {
  const BuiltGraph built = build_routing_graph(grid);
  PlanOptions opt = params.options;
  opt.variant = variant;
  opt.time_limit_s = time_limit_s;
  opt.validate = false;  // the harness validates every plan itself, in the parent
  const PlanResult res = solve(built, inst, opt);
  if (!res.solution.paths.empty()) {
    SolutionMeta meta;
    meta.solver = "tracs";
    meta.solved = res.status == PlanStatus::kSolved;
    meta.comp_time_ms = res.metrics.planning_ms;
    write_file_atomic(plan_file, [&](std::ostream& out) {
      if (variant == Variant::kStay) {
        write_solution_text(out, grid, inst, res.solution, meta);
      } else {
        write_solution_json(out, grid, inst, res.solution, meta);
      }
    });
  }
  nlohmann::json report = {{"status", std::string(to_string(res.status))},
                           {"message", res.message},
                           {"planning_ms", res.metrics.planning_ms},
                           {"graph_ms", res.metrics.graph_ms},
                           {"scheduler_holds", res.metrics.scheduler.contention_events}};
  return report.dump();
}

TracsChildReport parse_tracs_child_output(const std::string& json) {
  TracsChildReport r;
  try {
    const auto j = nlohmann::json::parse(json);
    r.status = j.value("status", "");
    r.message = j.value("message", "");
    r.planning_ms = j.value("planning_ms", 0.0);
    r.graph_ms = j.value("graph_ms", 0.0);
    r.scheduler_holds = j.value("scheduler_holds", std::int64_t{-1});
  } catch (const nlohmann::json::exception& e) {
    r.status = "error";
    r.message = std::string("garbled report from the planner child: ") + e.what();
  }
  return r;
}

}  // namespace tracs::harness
