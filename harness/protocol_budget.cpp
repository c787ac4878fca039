// Incremental budget (paper Table II, Fig. 4): N = start * 2^k per planner until a run fails
// or needs more than the budget; the answer is the largest N solved 100% within it.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <memory>

#include "bench_instance.hpp"
#include "protocol_common.hpp"
#include "protocols.hpp"
#include "run_session.hpp"

namespace tracs::harness {

namespace {

bool within_budget(const RunRecord& r, double budget_s) {
  return r.solved && r.planning_ms <= budget_s * 1000.0;
}

struct Ladder {
  std::size_t largest = 0;     // largest N solved within the budget (0: none)
  double time_at_largest = 0;  // its planning time, seconds
  std::string stop;            // why the doubling stopped
};

std::string budget_summary(const BudgetOptions& o, const std::string& label,
                           const std::vector<Planner>& planners, const std::map<std::string, Ladder>& ladders,
                           const std::vector<RunRecord>& runs) {
  const double budget = o.common.time_limit_s;
  std::string md = summary_preamble(fmt::format("Planning budget: {} warehouse", label), o.common);
  md += fmt::format(
      "Budget {} s per run. N = {}·2^k, seed {}, variant `{}`; the doubling "
      "stops at the first run that is not solved (100% success, valid) within "
      "the budget.\n\n",
      budget, o.start, o.seed, to_string(o.variant));
  md += "## Largest fleet solved within the budget (the layout of the paper's Table II)\n\n";
  md += md_header({"Planner", fmt::format("Largest N ({})", label), "Time at that N (s)", "Stopped because"});
  for (const auto& p : planners) {
    const auto it = ladders.find(p.name);
    if (it == ladders.end()) continue;
    const Ladder& l = it->second;
    md += md_row({p.name, l.largest ? std::to_string(l.largest) : "none",
                  l.largest ? fmt_num(l.time_at_largest, 2) : "–", l.stop});
  }
  md += "\n## Every run\n\n";
  md += md_header({"Planner", "N", "Status", "Valid", "SR", "Time (s)", "Graph (s)", "Makespan", "Flowtime",
                   "Peak RSS (MB)"});
  for (const auto& r : runs) {
    md += md_row({r.planner, std::to_string(r.n), r.status, r.valid ? "yes" : "no", fmt_pct(r.success_rate),
                  fmt_num(r.planning_ms / 1000.0, 2), fmt_num(r.graph_ms / 1000.0, 2),
                  fmt_num(static_cast<double>(r.makespan), 0), fmt_num(static_cast<double>(r.flowtime), 0),
                  fmt_num(r.peak_rss_mb, 0)});
  }
  md +=
      "\nFigure: `budget.png` (largest N per planner; planning time against N on log–log "
      "axes with the budget line; success rate against N).\n";
  return md;
}

}  // namespace

int run_budget(const BudgetOptions& o) {
  std::string label;
  const Grid grid = load_map(o.map, label);
  const auto map_file = write_instance_map(grid, label, o.common.out_dir);
  const auto planners = planner_list(o.common);
  const std::size_t cap = o.max_n ? std::min(o.max_n, grid.free_count()) : grid.free_count();
  std::size_t steps = 0;
  for (std::size_t n = o.start; n > 0 && n <= cap; n *= 2) ++steps;
  RunSession session(o.common.out_dir, {"preset", "budget_s", "start", "within_budget"},
                     steps * planners.size());
  auto settings = run_settings(o.common, "budget",
                               {{"preset", label},
                                {"budget_s", fmt::format("{}", o.common.time_limit_s)},
                                {"start", std::to_string(o.start)}});
  // One instance per N, shared by every planner.
  std::map<std::size_t, std::unique_ptr<BenchInstance>> instances;
  std::map<std::string, Ladder> ladders;
  std::vector<RunRecord> runs;
  bool tracs_reached_any = false;
  for (const auto& p : planners) {
    Ladder& l = ladders[p.name];
    l.stop = fmt::format("reached N cap {}", cap);
    for (std::size_t n = o.start; n > 0 && n <= cap; n *= 2) {
      auto& inst = instances[n];
      if (!inst) {
        inst = std::make_unique<BenchInstance>(
            seeded_instance(grid, label, map_file, n, o.seed, o.common.out_dir));
      }
      if (!p.is_tracs() && o.variant != Variant::kStay) break;
      RunResult res = session.run(p, *inst, o.variant, settings, [&](RunRecord& r) {
        r.params["within_budget"] = within_budget(r, o.common.time_limit_s) ? "true" : "false";
      });
      const RunRecord& r = res.record;
      const bool ok = within_budget(r, o.common.time_limit_s);
      runs.push_back(r);
      if (!ok) {
        l.stop = fmt::format(
            "N={}: {}", n,
            r.solved ? fmt::format("{:.1f} s over the budget", r.planning_ms / 1000.0) : r.status);
        break;
      }
      l.largest = n;
      l.time_at_largest = r.planning_ms / 1000.0;
      if (p.is_tracs()) tracs_reached_any = true;
    }
  }
  write_text(o.common.out_dir / "summary.md", budget_summary(o, label, planners, ladders, runs));
  draw_figure(o.common, "bench_budget.py",
              {session.csv_path().string(), (o.common.out_dir / "budget.png").string(),
               fmt::format("{}", o.common.time_limit_s)});
  std::cerr << fmt::format("budget: {} runs, results in {}\n", session.done(), o.common.out_dir.string());
  return (!o.common.run_tracs || tracs_reached_any) ? 0 : 1;
}

}  // namespace tracs::harness
