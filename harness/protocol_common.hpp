// Pieces every protocol shares: the planner list, the map, aggregation over runs, Markdown.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner_run.hpp"
#include "protocols.hpp"
#include "run_record.hpp"
#include "tracs/grid.hpp"

namespace tracs::harness {

// TRACS first (unless disabled), then the peers in the order given.
std::vector<Planner> planner_list(const CommonOptions& o);

RunSettings run_settings(const CommonOptions& o, const std::string& protocol,
                         std::map<std::string, std::string> params);

// The grid and its label (the preset name, or the map file's stem).
Grid load_map(const MapChoice& m, std::string& label);

// Aggregate over a group of runs (e.g. one planner at one N over seeds).
struct Aggregate {
  int runs = 0;
  int valid = 0;
  int solved = 0;
  double success_mean = 0.0;  // invalid and failed runs count as 0
  double planning_s_median = 0.0;
  double makespan_mean = -1.0;  // over valid runs; -1 when none
  double flowtime_mean = -1.0;
  double lower_bound_mean = -1.0;
  double cell_visits_mean = -1.0;
  double contention_mean = -1.0;
  double peak_rss_mb_max = 0.0;
  double at_goal_mean = -1.0;  // robots ending on their goal, valid or not (-1: no plan)
  double graph_s_median = 0.0;
};
Aggregate aggregate(const std::vector<const RunRecord*>& runs);

// Runs matching pred.
std::vector<const RunRecord*> select(const std::vector<RunRecord>& all,
                                     const std::function<bool(const RunRecord&)>& pred);

// Markdown helpers; "–" for absent numbers.
std::string md_row(const std::vector<std::string>& cells);
std::string md_header(const std::vector<std::string>& cells);
std::string fmt_num(double v, int decimals);
std::string fmt_pct(double v);

// The machine, the date and the exact command line, for the top of summary.md.
std::string summary_preamble(const std::string& title, const CommonOptions& o);

void write_text(const std::filesystem::path& file, const std::string& text);

// Draws a figure with scripts/plots/<script>; a warning (not an error) when it cannot.
void draw_figure(const CommonOptions& o, const std::string& script, const std::vector<std::string>& args);

}  // namespace tracs::harness
