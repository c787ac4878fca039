// MovingAI benchmark instances (SPEC §5): a map, its scens, the first N rows, `stay`.
#include <fmt/format.h>

#include <iostream>

#include "bench_instance.hpp"
#include "protocol_common.hpp"
#include "protocols.hpp"
#include "run_session.hpp"
#include "tracs/map_io.hpp"

namespace tracs::harness {

namespace {

std::string movingai_summary(const MovingaiOptions& o, const std::string& label,
                             const std::vector<Planner>& planners, const std::vector<RunRecord>& runs) {
  std::string md = summary_preamble(fmt::format("MovingAI: {}", label), o.common);
  md += fmt::format(
      "{} scen file(s), the first N rows of each, variant `stay`. *Solved* counts "
      "scens where the plan was valid with every robot at its goal.\n\n",
      o.scens.size());
  md += md_header(
      {"Planner", "N", "Solved", "SR", "Time (s)", "Makespan", "Flowtime", "Flowtime LB", "Peak RSS (MB)"});
  for (const auto& p : planners) {
    for (std::size_t n : o.ns) {
      const auto g = select(runs, [&](const RunRecord& r) {
        return r.planner == p.name && r.n == static_cast<std::int64_t>(n);
      });
      if (g.empty()) continue;
      const Aggregate a = aggregate(g);
      md +=
          md_row({p.name, std::to_string(n), fmt::format("{}/{}", a.solved, a.runs), fmt_pct(a.success_mean),
                  fmt_num(a.planning_s_median, 2), fmt_num(a.makespan_mean, 1), fmt_num(a.flowtime_mean, 0),
                  fmt_num(a.lower_bound_mean, 0), fmt_num(a.peak_rss_mb_max, 0)});
    }
  }
  md += "\nFigure: `movingai.png` (solved scens and median planning time against N).\n";
  return md;
}

}  // namespace

int run_movingai(const MovingaiOptions& o) {
  const Grid grid = read_map(o.map_file);
  const std::string label = o.map_file.stem().string();
  const auto planners = planner_list(o.common);
  RunSession session(o.common.out_dir, {}, o.scens.size() * o.ns.size() * planners.size());
  const auto settings = run_settings(o.common, "movingai", {});
  std::vector<RunRecord> runs;
  bool tracs_ok = true;
  for (std::size_t n : o.ns) {
    for (const auto& scen : o.scens) {
      const BenchInstance inst = scen_instance(grid, o.map_file, scen, n);
      for (const auto& p : planners) {
        runs.push_back(session.run(p, inst, Variant::kStay, settings).record);
        if (p.is_tracs() && !runs.back().solved) tracs_ok = false;
      }
    }
  }
  write_text(o.common.out_dir / "summary.md", movingai_summary(o, label, planners, runs));
  draw_figure(o.common, "bench_movingai.py",
              {session.csv_path().string(), (o.common.out_dir / "movingai.png").string()});
  std::cerr << fmt::format("movingai: {} runs, results in {}\n", session.done(), o.common.out_dir.string());
  return tracs_ok ? 0 : 1;
}

}  // namespace tracs::harness
