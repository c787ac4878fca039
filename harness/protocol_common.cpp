#include "protocol_common.hpp"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <thread>

#include "preset_grid.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/map_io.hpp"

namespace tracs::harness {

std::vector<Planner> planner_list(const CommonOptions& o) {
  std::vector<Planner> out;
  if (o.run_tracs) out.push_back({"tracs", ""});
  for (const auto& p : o.peers) out.push_back({p.name, p.command});
  return out;
}

RunSettings run_settings(const CommonOptions& o, const std::string& protocol,
                         std::map<std::string, std::string> params) {
  RunSettings s;
  s.protocol = protocol;
  s.out_dir = o.out_dir;
  s.time_limit_s = o.time_limit_s;
  s.keep_plans = o.keep_plans;
  s.tracs = o.tracs;
  s.params = std::move(params);
  return s;
}

Grid load_map(const MapChoice& m, std::string& label) {
  if (!m.map_file.empty()) {
    label = m.map_file.stem().string();
    return read_map(m.map_file);
  }
  label = m.preset;
  return preset_grid(m.preset);
}

std::vector<const RunRecord*> select(const std::vector<RunRecord>& all,
                                     const std::function<bool(const RunRecord&)>& pred) {
  std::vector<const RunRecord*> out;
  for (const auto& r : all) {
    if (pred(r)) out.push_back(&r);
  }
  return out;
}

Aggregate aggregate(const std::vector<const RunRecord*>& runs) {
  Aggregate a;
  a.runs = static_cast<int>(runs.size());
  if (runs.empty()) return a;
  std::vector<double> times, graph;
  double sr = 0, ms = 0, ft = 0, lb = 0, cv = 0, ce = 0, goal = 0;
  int with_goal = 0;
  for (const RunRecord* r : runs) {
    sr += r->success_rate;
    graph.push_back(r->graph_ms / 1000.0);
    if (r->robots_at_goal >= 0) {
      goal += static_cast<double>(r->robots_at_goal);
      ++with_goal;
    }
    times.push_back(r->planning_ms / 1000.0);
    a.peak_rss_mb_max = std::max(a.peak_rss_mb_max, r->peak_rss_mb);
    if (r->solved) ++a.solved;
    if (!r->valid) continue;
    ++a.valid;
    ms += static_cast<double>(r->makespan);
    ft += static_cast<double>(r->flowtime);
    lb += static_cast<double>(r->lower_bound);
    cv += static_cast<double>(r->cell_visits);
    ce += static_cast<double>(r->contention_events);
  }
  a.success_mean = sr / a.runs;
  std::sort(times.begin(), times.end());
  const std::size_t m = times.size();
  a.planning_s_median = m % 2 ? times[m / 2] : 0.5 * (times[m / 2 - 1] + times[m / 2]);
  std::sort(graph.begin(), graph.end());
  a.graph_s_median = m % 2 ? graph[m / 2] : 0.5 * (graph[m / 2 - 1] + graph[m / 2]);
  if (with_goal > 0) a.at_goal_mean = goal / with_goal;
  if (a.valid > 0) {
    a.makespan_mean = ms / a.valid;
    a.flowtime_mean = ft / a.valid;
    a.lower_bound_mean = lb / a.valid;
    a.cell_visits_mean = cv / a.valid;
    a.contention_mean = ce / a.valid;
  }
  return a;
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  return s + "\n";
}

std::string md_header(const std::vector<std::string>& cells) {
  std::string sep = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) sep += i == 0 ? "---|" : "---:|";
  return md_row(cells) + sep + "\n";
}

std::string fmt_num(double v, int decimals) {
  if (v < 0) return "–";
  return fmt::format("{:.{}f}", v, decimals);
}

std::string fmt_pct(double v) { return fmt::format("{:.1f}%", 100.0 * v); }

namespace {
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}
}  // namespace

std::string summary_preamble(const std::string& title, const CommonOptions& o) {
  utsname u{};
  ::uname(&u);
  char date[64] = "";
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return fmt::format(
      "# {}\n\nCommand: `{}`\n\nMachine: {}, {} {}, {} hardware threads; {}. Times are wall "
      "clock on a machine that may be shared. Per-run limit: {} s. `valid` is the verdict of "
      "the independent validator on the plan file, for every planner.\n\n",
      title, o.command_line, cpu_model(), u.sysname, u.machine, std::thread::hardware_concurrency(), date,
      o.time_limit_s);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  write_file_atomic(file, [&](std::ostream& out) { out << text; });
}

void draw_figure(const CommonOptions& o, const std::string& script, const std::vector<std::string>& args) {
  if (!o.draw) return;
  o.draw(script, args);
}

}  // namespace tracs::harness
