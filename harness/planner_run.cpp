#include "planner_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <system_error>

#include "child_process.hpp"
#include "peer_command.hpp"
#include "plan_check.hpp"

namespace tracs::harness {

double kill_after_s(double time_limit_s) { return time_limit_s + std::clamp(0.1 * time_limit_s, 1.0, 30.0); }

namespace {

std::string run_stem(const Planner& p, const BenchInstance& inst, Variant v) {
  return fmt::format("{}-{}-{}-n{}-s{}-{}", p.name, inst.map_label, inst.scen_label, inst.n, inst.seed,
                     to_string(v));
}

RunRecord base_record(const Planner& p, const BenchInstance& inst, Variant v, const RunSettings& s) {
  RunRecord r;
  r.protocol = s.protocol;
  r.planner = p.name;
  r.map = inst.map_label;
  r.scen = inst.scen_label;
  r.n = static_cast<std::int64_t>(inst.n);
  r.seed = inst.seed;
  r.variant = std::string(to_string(v));
  r.time_limit_s = s.time_limit_s;
  r.lower_bound = inst.lower_bound;
  r.params = s.params;
  for (const auto& [k, val] : tracs_param_columns(s.tracs)) {
    r.params[k] = p.is_tracs() ? val : "";
  }
  r.params["command"] = p.command;
  return r;
}

// Fills the outcome fields from the validator's verdict on the plan file.
void judge_plan(RunRecord& r, RunResult& out, const BenchInstance& inst, Variant v,
                const std::filesystem::path& plan_file) {
  const PlanCheck c = check_plan_file(*inst.grid, inst.robots, plan_file, v);
  if (!c.readable) {
    r.status = "unreadable";
    r.message = c.error;
    return;
  }
  out.stats = c.stats;
  r.robots_at_goal = c.stats.robots_at_goal;
  r.valid = c.valid;
  r.violations = c.violations;
  if (!c.valid) {
    r.status = c.only_goal_violations ? "partial" : "invalid";
    if (c.only_goal_violations) {  // collision-free: its traffic counts are meaningful
      r.cell_visits = c.stats.cell_visits;
      r.contention_events = c.stats.held_events;
    }
    r.success_rate = 0.0;  // an invalid plan solves nothing, whatever it claims
    r.message = c.error;
    return;
  }
  r.success_rate = c.stats.success_rate;
  r.solved = true;  // the validator checks that every robot ends on its goal
  r.status = "ok";
  r.makespan = c.makespan;
  r.flowtime = c.soc;
  r.cell_visits = c.stats.cell_visits;
  r.contention_events = c.stats.held_events;
}

}  // namespace

RunResult run_planner(const Planner& planner, const BenchInstance& inst, Variant variant,
                      const RunSettings& s) {
  RunResult out;
  RunRecord& r = out.record;
  r = base_record(planner, inst, variant, s);
  const std::string stem = run_stem(planner, inst, variant);
  const auto plans = s.out_dir / "plans";
  std::filesystem::create_directories(plans);
  const auto plan_file =
      plans / (stem + (variant == Variant::kVanish && planner.is_tracs() ? ".json" : ".txt"));
  std::error_code ec;
  std::filesystem::remove(plan_file, ec);  // a stale plan must never be judged
  const auto kill_after =
      std::chrono::milliseconds(static_cast<std::int64_t>(kill_after_s(s.time_limit_s) * 1000.0));

  ChildResult c;
  TracsChildReport info;
  if (planner.is_tracs()) {
    c = run_in_child(
        [&](std::string& res) {
          res = tracs_child_main(*inst.grid, inst.robots, variant, s.tracs, s.time_limit_s, plan_file);
        },
        kill_after);
    if (c.status == ChildStatus::kExited && c.exit_code == 0) {
      info = parse_tracs_child_output(c.output);
    }
    r.planning_ms = info.planning_ms;
    r.graph_ms = info.graph_ms;
    r.planner_contention_events = info.scheduler_holds;
  } else {
    const auto logs = s.out_dir / "logs";
    std::filesystem::create_directories(logs);
    const std::string cmd =
        expand_command(planner.command, {{"map", inst.map_file.string()},
                                         {"scen", inst.scen_file.string()},
                                         {"n", std::to_string(inst.n)},
                                         {"seed", std::to_string(inst.seed)},
                                         {"time_limit", fmt::format("{}", s.time_limit_s)},
                                         {"out", plan_file.string()}});
    c = run_shell(cmd, kill_after, logs / (stem + ".log"));
    r.planning_ms = c.wall_ms;  // a peer's whole run: we cannot see inside it
  }
  r.wall_ms = c.wall_ms;
  r.peak_rss_mb = c.peak_rss_mb;

  if (c.status == ChildStatus::kTimedOut) {
    r.status = "timeout";
    r.message = fmt::format("killed after {:.1f} s (limit {} s)", c.wall_ms / 1000.0, s.time_limit_s);
  } else if (c.status == ChildStatus::kSignaled) {
    r.status = "crashed";
    r.message = fmt::format("killed by signal {}", c.signal);
  } else if (c.status == ChildStatus::kNotStarted) {
    r.status = "error";
    r.message = "could not fork";
  } else if (!std::filesystem::exists(plan_file)) {
    r.status = "no_output";
    r.message = planner.is_tracs() ? info.message : fmt::format("exit code {}, no plan written", c.exit_code);
  } else {
    judge_plan(r, out, inst, variant, plan_file);
    if (planner.is_tracs() && !info.status.empty() && info.status != "solved") {
      r.message += (r.message.empty() ? "" : "; ") + ("planner status " + info.status);
    }
  }
  if (planner.is_tracs() && r.status != "ok" && r.message.empty()) r.message = info.message;
  if (!s.keep_plans) std::filesystem::remove(plan_file, ec);
  return out;
}

}  // namespace tracs::harness
