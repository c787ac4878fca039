// Reading the lacam3 / mapf-visualizer text format (solution_io.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <istream>
#include <iterator>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string_view>

#include "solution_formats.hpp"
#include "tracs/input_error.hpp"

namespace tracs::detail {

namespace {

// Reads "(x,y),(x,y),...," (final comma optional, blanks tolerated) from a step or a header line.
class TupleReader {
 public:
  TupleReader(std::string_view s, const std::string& name, int line)
      : p_(s.data()), end_(s.data() + s.size()), name_(name), line_(line) {}

  bool next(Point& out) {
    blank();
    if (p_ == end_) return false;
    expect('(');
    out.x = integer();
    expect(',');
    out.y = integer();
    expect(')');
    blank();
    if (p_ != end_ && *p_ == ',') ++p_;
    return true;
  }

  long long integer() {
    blank();
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(p_, end_, v);
    if (ec != std::errc() || v < -(1LL << 31) || v >= (1LL << 31)) fail("expected an integer");
    p_ = ptr;
    blank();
    return v;
  }

  void expect(char c) {
    blank();
    if (p_ == end_ || *p_ != c) fail(fmt::format("expected '{}'", c));
    ++p_;
  }

  [[noreturn]] void fail(const std::string& what) const {
    const std::string_view rest(p_, static_cast<std::size_t>(std::min<std::ptrdiff_t>(end_ - p_, 20)));
    throw InputError(name_, line_, fmt::format("{} at '{}'", what, p_ == end_ ? "end of line" : rest));
  }

 private:
  void blank() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
  }

  const char* p_;
  const char* end_;
  const std::string& name_;
  int line_;
};

Cell checked_cell(const Grid& grid, Point p, const std::string& name, int line, std::size_t robot) {
  if (!grid.contains(p)) {
    throw InputError(name, line,
                     fmt::format("robot {} at ({},{}) is outside the {}x{} map", robot, p.x, p.y,
                                 grid.width(), grid.height()));
  }
  return grid.cell(p);
}

long long header_int(std::string_view value, const std::string& key, const std::string& name, int line,
                     long long lo) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || ptr != value.data() + value.size() || v < lo) {
    throw InputError(
        name, line,
        fmt::format("'{}=' expects {}integer, got '{}'", key, lo == 0 ? "a non-negative " : "an ", value));
  }
  return v;
}

void read_header_line(SolutionFile& f, std::string_view text, const std::string& name, int line) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(name, line, fmt::format("expected 'key=value' in the header, got '{}'", text));
  }
  const std::string key(text.substr(0, eq));
  const std::string_view value = text.substr(eq + 1);
  // Some tools leave values they do not know empty (`comp_time=`): treat as absent.
  if (value.empty()) return;
  if (key == "agents") {
    f.agents = static_cast<std::size_t>(header_int(value, key, name, line, 0));
  } else if (key == "map_file") {
    f.meta.map_file = std::string(value);
  } else if (key == "solver") {
    f.meta.solver = std::string(value);
  } else if (key == "solved") {
    if (value != "0" && value != "1") {
      throw InputError(name, line, fmt::format("'solved=' expects 0 or 1, got '{}'", value));
    }
    f.meta.solved = value == "1";
  } else if (key == "soc") {
    f.soc = header_int(value, key, name, line, std::numeric_limits<long long>::min());
  } else if (key == "makespan") {
    f.makespan = header_int(value, key, name, line, std::numeric_limits<long long>::min());
  } else if (key == "comp_time") {
    double v = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size()) {
      throw InputError(name, line, fmt::format("'comp_time=' expects a number, got '{}'", value));
    }
    f.meta.comp_time_ms = v;
  } else if (key == "starts" || key == "goals") {
    auto& out = key == "starts" ? f.starts : f.goals;
    TupleReader r(value, name, line);
    for (Point p; r.next(p);) out.push_back(p);
  }
  // Any other key (seed=, soc_lb=, sum_of_loss=, checkpoints=, ...) is informational.
}

// Appends step line `text` to the robot-major paths; robots the line lacks get kNoCell.
void read_step_line(SolutionFile& f, std::string_view text, const std::string& name, int line,
                    const Grid& grid, long long& steps) {
  TupleReader r(text, name, line);
  const long long t = r.integer();
  r.expect(':');
  if (t < steps) {
    throw InputError(name, line, fmt::format("step {} comes after step {}", t, steps - 1));
  }
  // Holes are stored, so a wild jump must not allocate without bound.
  if (t - steps > 100'000) {
    throw InputError(name, line, fmt::format("step {} jumps too far after step {}", t, steps - 1));
  }
  auto& paths = f.solution.paths;
  for (; steps < t; ++steps) {  // skipped steps stay visible as holes
    for (auto& p : paths) p.push_back(kNoCell);
  }
  std::size_t robot = 0;
  for (Point p; r.next(p); ++robot) {
    const Cell c = checked_cell(grid, p, name, line, robot);
    if (robot == paths.size()) paths.emplace_back(static_cast<std::size_t>(steps), kNoCell);
    paths[robot].push_back(c);
  }
  for (; robot < paths.size(); ++robot) paths[robot].push_back(kNoCell);
  ++steps;
}

std::string_view trimmed(const std::string& s) {
  std::string_view v(s);
  while (!v.empty() && (v.back() == '\r' || v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
  return v;
}

}  // namespace

SolutionFile parse_solution_text(std::istream& in, const std::string& name, const Grid& grid,
                                 int lines_before) {
  SolutionFile f;
  f.format = SolutionFormat::kText;
  f.meta.solver.clear();
  std::string raw;
  int line = lines_before;
  bool any = false;
  bool in_solution = false;
  long long steps = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string_view text = trimmed(raw);
    if (text.empty()) continue;  // lacam3 may write an empty message line
    any = true;
    if (in_solution) {
      read_step_line(f, text, name, line, grid, steps);
    } else if (text == "solution=") {
      in_solution = true;
    } else {
      read_header_line(f, text, name, line);
    }
  }
  if (!any) throw InputError(name, 0, "empty file");
  if (!in_solution && f.meta.solved) {
    throw InputError(name, line, "no 'solution=' line: the file holds no plan");
  }
  return f;
}

}  // namespace tracs::detail
