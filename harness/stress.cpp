#include "stress.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"
#include "csv_writer.hpp"
#include "plan_check.hpp"
#include "planner_run.hpp"
#include "protocol_common.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/rng.hpp"
#include "tracs/rough_layout.hpp"
#include "tracs/scen_io.hpp"
#include "tracs_child.hpp"

namespace tracs::harness {

namespace {

int pick(Rng& rng, int lo, int hi) { return lo + static_cast<int>(rng.below(hi - lo + 1)); }

WarehouseLayout random_layout(Rng& rng) {
  WarehouseLayout l;
  l.shelf_length = pick(rng, 2, 12);
  l.shelf_depth = pick(rng, 1, 3);
  l.aisle_width = pick(rng, 1, 3);
  l.cross_aisle_width = pick(rng, 1, 3);
  l.block_rows = pick(rng, 1, 8);
  l.block_cols = pick(rng, 1, 6);
  l.border = pick(rng, 0, 2);
  l.workstation_left = pick(rng, 0, 6);
  l.workstation_right = pick(rng, 0, 6);
  l.wall = rng.below(4) != 0;
  return l;
}

struct RunOutcome {
  std::string outcome;
  std::string planner_status;
  std::int64_t robots_at_goal = -1;
  std::int64_t makespan = -1;
  std::int64_t flowtime = -1;
  std::string message;
};

// The verdict on one finished child: the validator's, never the planner's own.
RunOutcome judge(const ChildResult& c, const Grid& grid, const Instance& inst, Variant v,
                 const std::filesystem::path& plan_file) {
  RunOutcome o;
  if (c.status == ChildStatus::kTimedOut) {
    o.outcome = "hung";
    o.message = fmt::format("killed after {:.1f} s", c.wall_ms / 1000.0);
    return o;
  }
  if (c.status == ChildStatus::kSignaled) {
    o.outcome = "crashed";
    o.message = fmt::format("killed by signal {}", c.signal);
    return o;
  }
  if (c.status != ChildStatus::kExited) {
    o.outcome = "error";
    o.message = "could not fork";
    return o;
  }
  if (c.exit_code != 0) {  // the child threw: an exception escaped the planner
    o.outcome = "crashed";
    o.message = fmt::format("planner child exited with code {}", c.exit_code);
    return o;
  }
  const TracsChildReport info = parse_tracs_child_output(c.output);
  o.planner_status = info.status;
  o.message = info.message;
  const bool claimed = info.status == "solved";
  if (!std::filesystem::exists(plan_file)) {
    o.outcome = claimed ? "invalid" : "unsolved";
    if (claimed) o.message = "planner claimed solved but wrote no plan";
    return o;
  }
  const PlanCheck check = check_plan_file(grid, inst, plan_file, v);
  if (!check.readable) {
    o.outcome = "invalid";
    o.message = "unreadable plan: " + check.error;
    return o;
  }
  o.robots_at_goal = check.stats.robots_at_goal;
  if (check.valid) {
    o.outcome = "solved";
    o.makespan = check.makespan;
    o.flowtime = check.soc;
  } else if (check.only_goal_violations && !claimed) {
    o.outcome = "unsolved";
  } else {
    o.outcome = "invalid";
    o.message = check.error + (claimed ? " (the planner claimed solved)" : "");
  }
  return o;
}

void keep_instance(const std::filesystem::path& dir, std::uint64_t seed, const Grid& grid,
                   const Instance& inst) {
  std::filesystem::create_directories(dir);
  const std::string stem = fmt::format("stress-{}", seed);
  std::ofstream(dir / (stem + ".map")) << [&] {
    std::ostringstream s;
    write_map(s, grid);
    return s.str();
  }();
  std::ofstream scen(dir / (stem + ".scen"));
  write_scen(scen, scen_rows(grid, inst, stem + ".map"));
}

std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) return "none";
  std::string s;
  for (std::uint64_t x : seeds) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

void write_summary(const StressOptions& o, const StressSummary& s, double seconds) {
  std::string md = "# Stress runs\n\n";
  md += fmt::format("Command: `{}`\n\n", o.command_line.empty() ? "(library call)" : o.command_line);
  md += fmt::format(
      "{} runs, seeds {}..{}, {}per-run time limit {} s, N up to {:.0f}% of the free "
      "cells; {:.0f} s in total.\n\n",
      s.runs, o.seed, o.seed + o.count - 1, o.irregular ? "roughened warehouses, " : "", o.time_limit_s,
      o.max_density * 100, seconds);
  md += "| solved | unsolved | invalid | crashed | hung | error |\n|---:|---:|---:|---:|---:|---:|\n";
  md += fmt::format("| {} | {} | {} | {} | {} | {} |\n\n", s.solved, s.unsolved, s.invalid, s.crashed, s.hung,
                    s.errors);
  md += fmt::format(
      "Unsolved seeds (map and scen in unsolved/; repeat one with `tracs bench stress --count 1 --seed "
      "SEED{} "
      "--out DIR`): {}\n\n",
      o.irregular ? " --irregular" : "", seed_list(s.unsolved_seeds));
  md +=
      "Failed seeds (invalid, crashed, hung; map and scen in failures/): " + seed_list(s.failed_seeds) + "\n";
  write_text(o.out_dir / "summary.md", md);
}

}  // namespace

Grid stress_grid(const StressCase& c) {
  Grid g = generate_warehouse(c.layout);
  return c.irregular ? roughen(g, c.seed) : g;
}

StressCase stress_case(std::uint64_t seed, double max_density, bool irregular) {
  Rng rng(seed ^ 0x5eed5eed5eedULL);
  StressCase c;
  c.seed = seed;
  c.irregular = irregular;
  // Layouts without border, workstations or cross aisles can split into several regions (or
  // have no free cell): robots live in the largest one, so its size caps N; redraw when it
  // holds fewer than 4 cells.
  std::size_t region = 0;
  for (int attempt = 0; region < 4; ++attempt) {
    if (attempt == 1000) throw std::logic_error("stress_case: no usable layout drawn");
    c.layout = random_layout(rng);
    const Components comp = connected_components(stress_grid(c));
    const std::int32_t largest = comp.largest();
    region = largest < 0 ? 0 : static_cast<std::size_t>(comp.size[largest]);
  }
  const auto cap = static_cast<std::size_t>(max_density * static_cast<double>(region));
  c.n = 1 + static_cast<std::size_t>(rng.below(std::max<std::size_t>(cap, 1)));
  c.options.variant = rng.below(2) == 0 ? Variant::kStay : Variant::kVanish;
  c.options.rho = 0.1 + 0.9 * static_cast<double>(rng.below(1001)) / 1000.0;
  c.options.headway = pick(rng, 0, 3);
  c.options.router.k = pick(rng, 1, 6);
  c.options.reorder = seed % 2 == 1;  // from the seed, not the stream: the same draws as before
  if (seed % 3 == 2) {                // likewise
    c.options.improve = true;
    c.options.improvement.time_s = 0;
    c.options.improvement.iterations = 50;
    c.options.improvement.threads = seed % 6 == 5 ? 2 : 1;  // the parallel rounds on every other
  }
  return c;
}

StressSummary run_stress(const StressOptions& o) {
  std::filesystem::create_directories(o.out_dir / "plans");
  CsvWriter csv(
      o.out_dir / "stress.csv",
      {"seed",           "width",    "height",   "free_cells", "n",           "variant", "rho",
       "headway",        "k",        "reorder",  "improve",    "irregular",   "outcome", "planner_status",
       "robots_at_goal", "makespan", "flowtime", "wall_ms",    "peak_rss_mb", "message"});
  StressSummary sum;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  const auto kill_after =
      std::chrono::milliseconds(static_cast<std::int64_t>(kill_after_s(o.time_limit_s) * 1000.0));
  for (std::size_t i = 0; i < o.count; ++i) {
    const std::uint64_t seed = o.seed + i;
    const StressCase c = stress_case(seed, o.max_density, o.irregular);
    const Grid grid = stress_grid(c);
    const Instance inst = random_instance(grid, c.n, seed);
    const Variant v = c.options.variant;
    if (o.keep_instances) keep_instance(o.out_dir / "instances", seed, grid, inst);
    const auto plan_file =
        o.out_dir / "plans" / fmt::format("{}.{}", seed, v == Variant::kStay ? "txt" : "json");
    std::error_code ec;
    std::filesystem::remove(plan_file, ec);
    const ChildResult child = run_in_child(
        [&](std::string& out) {
          out = tracs_child_main(grid, inst, v, TracsParams{c.options}, o.time_limit_s, plan_file);
        },
        kill_after);
    const RunOutcome r = judge(child, grid, inst, v, plan_file);
    ++sum.runs;
    if (r.outcome == "solved") {
      ++sum.solved;
    } else if (r.outcome == "unsolved") {
      ++sum.unsolved;
      sum.unsolved_seeds.push_back(seed);
      keep_instance(o.out_dir / "unsolved", seed, grid, inst);  // for other planners to try
    } else {
      (r.outcome == "invalid"   ? sum.invalid
       : r.outcome == "crashed" ? sum.crashed
       : r.outcome == "hung"    ? sum.hung
                                : sum.errors)++;
      sum.failed_seeds.push_back(seed);
      keep_instance(o.out_dir / "failures", seed, grid, inst);
    }
    const bool failed = r.outcome != "solved" && r.outcome != "unsolved";
    if (!failed) std::filesystem::remove(plan_file, ec);  // failures keep their plan
    csv.append({std::to_string(seed),
                std::to_string(grid.width()),
                std::to_string(grid.height()),
                std::to_string(grid.free_count()),
                std::to_string(c.n),
                std::string(to_string(v)),
                fmt::format("{:.4f}", c.options.rho),  // exact: 0.1 + 0.9 k / 1000
                std::to_string(c.options.headway),
                std::to_string(c.options.router.k),
                c.options.reorder ? "1" : "0",
                c.options.improve ? std::to_string(c.options.improvement.threads) : "0",
                c.irregular ? "1" : "0",
                r.outcome,
                r.planner_status,
                std::to_string(r.robots_at_goal),
                std::to_string(r.makespan),
                std::to_string(r.flowtime),
                fmt::format("{:.1f}", child.wall_ms),
                fmt::format("{:.1f}", child.peak_rss_mb),
                r.message.substr(0, 300)});
    const auto now = std::chrono::steady_clock::now();
    if (o.progress && (now - last > std::chrono::seconds(2) || i + 1 == o.count)) {
      last = now;
      std::cerr << fmt::format("\rstress {}/{}: solved {} unsolved {} failed {}", i + 1, o.count, sum.solved,
                               sum.unsolved, sum.failed_seeds.size())
                << (i + 1 == o.count ? "\n" : "") << std::flush;
    }
  }
  write_summary(o, sum, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return sum;
}

}  // namespace tracs::harness
