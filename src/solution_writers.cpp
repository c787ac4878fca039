// The writers of both solution formats (solution_io.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <string>

#include "solution_formats.hpp"

namespace tracs::detail {

long long settle_step(const std::vector<Cell>& path) {
  if (path.empty()) return 0;
  std::size_t c = path.size() - 1;
  while (c > 0 && path[c - 1] == path.back()) --c;
  return static_cast<long long>(c);
}

}  // namespace tracs::detail

namespace tracs {

void write_solution_text(std::ostream& out, const Grid& grid, const Instance& inst, const Solution& solution,
                         const SolutionMeta& meta) {
  if (solution.variant != Variant::kStay) {
    throw std::invalid_argument("the text solution format holds stay plans; write vanish plans as JSON");
  }
  if (solution.paths.size() != inst.size()) {
    throw std::invalid_argument(
        fmt::format("solution has {} paths for {} robots", solution.paths.size(), inst.size()));
  }
  long long soc = 0;
  long long makespan = 0;
  for (const auto& p : solution.paths) {
    if (p.empty()) throw std::invalid_argument("solution has an empty path");
    const long long c = detail::settle_step(p);
    soc += c;
    makespan = std::max(makespan, c);
  }
  std::string row;
  auto tuple = [&](Cell c) {
    const Point p = grid.point(c);
    fmt::format_to(std::back_inserter(row), "({},{}),", p.x, p.y);
  };
  out << "agents=" << inst.size() << "\nmap_file=" << meta.map_file << "\nsolver=" << meta.solver
      << "\nsolved=" << (meta.solved ? 1 : 0) << "\nsoc=" << soc << "\nmakespan=" << makespan
      << "\ncomp_time=" << fmt::format("{}", meta.comp_time_ms) << "\nstarts=";
  for (Cell c : inst.starts) tuple(c);
  row += "\ngoals=";
  for (Cell c : inst.goals) tuple(c);
  row += "\nsolution=\n";
  out << row;
  for (long long t = 0; t <= makespan; ++t) {
    row = fmt::format("{}:", t);
    for (const auto& p : solution.paths) {
      tuple(p[std::min<std::size_t>(static_cast<std::size_t>(t), p.size() - 1)]);
    }
    row += '\n';
    out << row;
  }
}

void write_solution_json(std::ostream& out, const Grid& grid, const Instance& inst, const Solution& solution,
                         const SolutionMeta& meta) {
  if (solution.paths.size() != inst.size()) {
    throw std::invalid_argument(
        fmt::format("solution has {} paths for {} robots", solution.paths.size(), inst.size()));
  }
  const bool stay = solution.variant == Variant::kStay;
  long long soc = 0;
  long long makespan = 0;
  std::vector<std::size_t> finish(inst.size());
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const auto& p = solution.paths[i];
    if (p.empty()) throw std::invalid_argument("solution has an empty path");
    finish[i] = stay ? static_cast<std::size_t>(detail::settle_step(p)) : p.size() - 1;
    soc += static_cast<long long>(finish[i]);
    makespan = std::max(makespan, static_cast<long long>(finish[i]));
  }
  nlohmann::json metrics = meta.metrics.is_object() ? meta.metrics : nlohmann::json::object();
  if (!metrics.contains("soc")) metrics["soc"] = soc;
  if (!metrics.contains("makespan")) metrics["makespan"] = makespan;
  const nlohmann::json params = meta.params.is_object() ? meta.params : nlohmann::json::object();

  auto xy = [&](std::string& s, Cell c) {
    const Point p = grid.point(c);
    fmt::format_to(std::back_inserter(s), "[{},{}]", p.x, p.y);
  };
  // One agent per line: compact, yet diffable and greppable.
  out << "{\"variant\":\"" << to_string(solution.variant)
      << "\",\"map\":" << nlohmann::json(meta.map_file).dump()
      << ",\"solver\":" << nlohmann::json(meta.solver).dump()
      << ",\"solved\":" << (meta.solved ? "true" : "false") << ",\n\"agents\":[\n";
  std::string s;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    s = fmt::format("{{\"id\":{},\"start\":", i);
    xy(s, inst.starts[i]);
    s += ",\"goal\":";
    xy(s, inst.goals[i]);
    fmt::format_to(std::back_inserter(s), ",\"finish\":{},\"path\":[", finish[i]);
    for (std::size_t t = 0; t <= finish[i]; ++t) {
      if (t > 0) s += ',';
      xy(s, solution.paths[i][t]);
    }
    s += i + 1 < inst.size() ? "]},\n" : "]}\n";
    out << s;
  }
  out << "],\n\"metrics\":" << metrics.dump() << ",\n\"params\":" << params.dump() << "}\n";
}

}  // namespace tracs
