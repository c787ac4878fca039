// Fixed scene (paper Table I, Figs. 3 and 8): one warehouse, N = 100..1000, several seeds.
#include <fmt/format.h>

#include <iostream>
#include <set>

#include "bench_instance.hpp"
#include "protocol_common.hpp"
#include "protocols.hpp"
#include "run_session.hpp"

namespace tracs::harness {

namespace {

std::string fixed_scene_summary(const FixedSceneOptions& o, const std::string& label,
                                const std::vector<Planner>& planners, const std::vector<RunRecord>& runs) {
  std::string md = summary_preamble(fmt::format("Fixed scene: {} warehouse", label), o.common);
  md += fmt::format(
      "Seeds 1..{} per N (random distinct starts and goals, `random_instance`). SR "
      "is the mean success rate over seeds (0 for an invalid or failed run), "
      "time the median planning time; makespan and flowtime are means over valid "
      "runs. Flowtime LB is the sum of BFS distances. *At goal*: mean robots whose path ends on "
      "their goal, also for plans the validator rejects (a *partial* plan is "
      "collision-free but leaves robots off their goals: SR 0).\n\n",
      o.seeds);
  for (Variant v : o.variants) {
    const std::string vs(to_string(v));
    md += fmt::format("## Variant `{}`\n\n", vs);
    md += md_header({"Planner", "N", "Runs", "Valid", "SR", "At goal", "Time (s)", "Graph (s)", "Makespan",
                     "Flowtime", "Flowtime LB", "Cell visits", "Contention", "Peak RSS (MB)"});
    for (const auto& p : planners) {
      for (std::size_t n : o.ns) {
        const auto g = select(runs, [&](const RunRecord& r) {
          return r.planner == p.name && r.variant == vs && r.n == static_cast<std::int64_t>(n);
        });
        if (g.empty()) continue;
        const Aggregate a = aggregate(g);
        md += md_row({p.name, std::to_string(n), std::to_string(a.runs), std::to_string(a.valid),
                      fmt_pct(a.success_mean), fmt_num(a.at_goal_mean, 1), fmt_num(a.planning_s_median, 2),
                      fmt_num(a.graph_s_median, 2), fmt_num(a.makespan_mean, 1), fmt_num(a.flowtime_mean, 0),
                      fmt_num(a.lower_bound_mean, 0), fmt_num(a.cell_visits_mean, 0),
                      fmt_num(a.contention_mean, 0), fmt_num(a.peak_rss_mb_max, 0)});
      }
    }
    const std::size_t top = o.ns.empty() ? 0 : *std::max_element(o.ns.begin(), o.ns.end());
    md += fmt::format("\n### At N = {} (the layout of the paper's Table I)\n\n", top);
    md += md_header({"Planner", "SR", "Time (s)", "Makespan", "Flowtime"});
    for (const auto& p : planners) {
      const auto g = select(runs, [&](const RunRecord& r) {
        return r.planner == p.name && r.variant == vs && r.n == static_cast<std::int64_t>(top);
      });
      if (g.empty()) continue;
      const Aggregate a = aggregate(g);
      md += md_row({p.name, fmt_pct(a.success_mean), fmt_num(a.planning_s_median, 2),
                    fmt_num(a.makespan_mean, 1), fmt_num(a.flowtime_mean, 0)});
    }
    md += "\n";
  }
  md +=
      "Figure: `fixed_scene.png` (success rate, planning time (log scale), makespan and "
      "flowtime against N).\n";
  return md;
}

}  // namespace

int run_fixed_scene(const FixedSceneOptions& o) {
  std::string label;
  const Grid grid = load_map(o.map, label);
  const auto map_file = write_instance_map(grid, label, o.common.out_dir);
  const auto planners = planner_list(o.common);
  std::size_t peers = planners.size() - (o.common.run_tracs ? 1 : 0);
  std::size_t per_instance = 0;
  for (Variant v : o.variants) {
    per_instance += (o.common.run_tracs ? 1 : 0) + (v == Variant::kStay ? peers : 0);
  }
  RunSession session(o.common.out_dir, {"preset", "seeds"},
                     o.ns.size() * static_cast<std::size_t>(o.seeds) * per_instance);
  const auto settings =
      run_settings(o.common, "fixed-scene", {{"preset", label}, {"seeds", std::to_string(o.seeds)}});
  std::vector<RunRecord> runs;
  bool tracs_ok = true;
  for (std::size_t n : o.ns) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      const BenchInstance inst =
          seeded_instance(grid, label, map_file, n, static_cast<std::uint64_t>(seed), o.common.out_dir);
      for (Variant v : o.variants) {
        for (const auto& p : planners) {
          // Peers plan the standard variant only (SPEC §1).
          if (!p.is_tracs() && v != Variant::kStay) continue;
          runs.push_back(session.run(p, inst, v, settings).record);
          if (p.is_tracs() && !runs.back().solved) tracs_ok = false;
        }
      }
    }
  }
  write_text(o.common.out_dir / "summary.md", fixed_scene_summary(o, label, planners, runs));
  draw_figure(o.common, "bench_fixed_scene.py",
              {session.csv_path().string(), (o.common.out_dir / "fixed_scene.png").string()});
  std::cerr << fmt::format("fixed-scene: {} runs, results in {}\n", session.done(),
                           o.common.out_dir.string());
  return tracs_ok ? 0 : 1;
}

}  // namespace tracs::harness
