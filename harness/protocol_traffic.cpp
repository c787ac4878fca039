// Traffic (paper Fig. 5): where robots go and where they are held, per cell, for one
// instance, every planner on the same robots.
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "bench_instance.hpp"
#include "protocol_common.hpp"
#include "protocols.hpp"
#include "run_session.hpp"
#include "tracs/atomic_file.hpp"

namespace tracs::harness {

namespace {

struct PlannerCells {
  std::string planner;
  PlanStats stats;
};

void write_cells(const std::filesystem::path& file, const Grid& grid,
                 const std::vector<PlannerCells>& cells) {
  write_file_atomic(file, [&](std::ostream& out) {
    out << "planner,x,y,visits,held\n";
    for (const auto& pc : cells) {
      for (std::size_t c = 0; c < grid.size(); ++c) {
        const auto v = pc.stats.visits_per_cell[c];
        const auto h = pc.stats.held_per_cell[c];
        if (v == 0 && h == 0) continue;
        const Point p = grid.point(static_cast<Cell>(c));
        out << pc.planner << ',' << p.x << ',' << p.y << ',' << v << ',' << h << '\n';
      }
    }
  });
}

std::string traffic_summary(const TrafficOptions& o, const std::string& label,
                            const std::vector<RunRecord>& runs) {
  std::string md = summary_preamble(fmt::format("Traffic: {} warehouse, N = {}", label, o.n), o.common);
  md += fmt::format(
      "Seed {}, variant `{}`. *Cell visits*: cells entered, summed over robots (the paper's "
      "occupancy total). *Contention events*: (robot, step) pairs where a robot waited although "
      "it still had a move to make later — read from the plan itself, so it is defined the same "
      "way for every planner. *Scheduler holds*: TRACS's own count of robots its scheduler held "
      "(SPEC §2), when the planner reports one. Per-cell counts are in `traffic_cells.csv`.\n\n",
      o.seed, to_string(o.variant));
  md += md_header({"Planner", "Status", "Valid", "SR", "At goal", "Time (s)", "Makespan", "Flowtime",
                   "Cell visits", "Contention events", "Scheduler holds"});
  for (const auto& r : runs) {
    md += md_row({r.planner, r.status, r.valid ? "yes" : "no", fmt_pct(r.success_rate),
                  fmt::format("{}/{}", r.robots_at_goal, r.n), fmt_num(r.planning_ms / 1000.0, 2),
                  fmt_num(static_cast<double>(r.makespan), 0), fmt_num(static_cast<double>(r.flowtime), 0),
                  fmt_num(static_cast<double>(r.cell_visits), 0),
                  fmt_num(static_cast<double>(r.contention_events), 0),
                  fmt_num(static_cast<double>(r.planner_contention_events), 0)});
  }
  md +=
      "\nFigure: `traffic.png` (per planner: occupancy = cell visits per cell, and contention "
      "events per cell).\n";
  return md;
}

}  // namespace

int run_traffic(const TrafficOptions& o) {
  std::string label;
  const Grid grid = load_map(o.map, label);
  const auto map_file = write_instance_map(grid, label, o.common.out_dir);
  const auto planners = planner_list(o.common);
  RunSession session(o.common.out_dir, {"preset"}, planners.size());
  const auto settings = run_settings(o.common, "traffic", {{"preset", label}});
  const BenchInstance inst = seeded_instance(grid, label, map_file, o.n, o.seed, o.common.out_dir);
  std::vector<RunRecord> runs;
  std::vector<PlannerCells> cells;
  bool tracs_ok = true;
  for (const auto& p : planners) {
    if (!p.is_tracs() && o.variant != Variant::kStay) continue;
    RunResult res = session.run(p, inst, o.variant, settings);
    // Heatmaps for collision-free plans only: valid ones, and partial ones (invalid solely
    // because some robots end off their goals; the row says so). A plan with collisions has no
    // traffic worth drawing.
    const bool collision_free = res.record.valid || res.record.status == "partial";
    if (collision_free && res.stats) {
      cells.push_back({p.name + (res.record.valid ? "" : " (partial)"), *res.stats});
    }
    if (p.is_tracs() && !res.record.solved) tracs_ok = false;
    runs.push_back(res.record);
  }
  const auto cells_csv = o.common.out_dir / "traffic_cells.csv";
  write_cells(cells_csv, grid, cells);
  write_text(o.common.out_dir / "summary.md", traffic_summary(o, label, runs));
  draw_figure(o.common, "bench_traffic.py",
              {map_file.string(), cells_csv.string(), session.csv_path().string(),
               (o.common.out_dir / "traffic.png").string()});
  std::cerr << fmt::format("traffic: {} runs, results in {}\n", session.done(), o.common.out_dir.string());
  return tracs_ok ? 0 : 1;
}

}  // namespace tracs::harness
