// Reading TRACS's JSON solution format (solution_io.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "json_lines.hpp"
#include "solution_formats.hpp"
#include "tracs/input_error.hpp"

namespace tracs::detail {

namespace {

using nlohmann::json;
using JsonPath = std::vector<std::string>;

class JsonReader {
 public:
  JsonReader(const std::string& text, const std::string& name, const Grid& grid)
      : text_(text), name_(name), grid_(grid) {}

  [[noreturn]] void fail(const JsonPath& at, const std::string& what) const {
    std::string where;
    for (const auto& t : at) where += "/" + t;
    throw InputError(name_, json_line_of(text_, at),
                     fmt::format("{}: {}", where.empty() ? "/" : where, what));
  }

  Point point(const json& v, const JsonPath& at) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer()) {
      fail(at, "expected [x, y] with integer coordinates");
    }
    const auto x = v[0].get<long long>();
    const auto y = v[1].get<long long>();
    if (x < -(1LL << 31) || x >= (1LL << 31) || y < -(1LL << 31) || y >= (1LL << 31)) {
      fail(at, "coordinate out of range");
    }
    return {static_cast<int>(x), static_cast<int>(y)};
  }

  std::vector<Cell> path(const json& v, const JsonPath& at) const {
    if (!v.is_array() || v.empty()) fail(at, "expected a non-empty array of [x, y]");
    std::vector<Cell> out;
    out.reserve(v.size());
    for (std::size_t t = 0; t < v.size(); ++t) {
      if (v[t].is_null()) {  // an explicit hole: reported by the validator as a missing step
        out.push_back(kNoCell);
        continue;
      }
      JsonPath here = at;
      here.push_back(std::to_string(t));
      const Point p = point(v[t], here);
      if (!grid_.contains(p)) {
        fail(here, fmt::format("({},{}) is outside the {}x{} map", p.x, p.y, grid_.width(), grid_.height()));
      }
      out.push_back(grid_.cell(p));
    }
    return out;
  }

  SolutionFile read(const json& root) const {
    if (!root.is_object()) fail({}, "expected a JSON object");
    SolutionFile f;
    f.format = SolutionFormat::kJson;
    f.meta.solver.clear();
    if (root.contains("variant")) {
      const auto v =
          root["variant"].is_string() ? parse_variant(root["variant"].get<std::string>()) : std::nullopt;
      if (!v) fail({"variant"}, "expected \"stay\" or \"vanish\"");
      f.solution.variant = *v;
      f.variant_given = true;
    }
    f.meta.map_file = text_field(root, "map");
    f.meta.solver = text_field(root, "solver");
    if (root.contains("solved")) {
      if (!root["solved"].is_boolean()) fail({"solved"}, "expected true or false");
      f.meta.solved = root["solved"].get<bool>();
    }
    for (const char* key : {"metrics", "params"}) {
      if (!root.contains(key)) continue;
      if (!root[key].is_object()) fail({key}, "expected an object");
      (std::string(key) == "metrics" ? f.meta.metrics : f.meta.params) = root[key];
    }
    const json& m = f.meta.metrics;
    if (m.contains("soc") && m["soc"].is_number_integer()) f.soc = m["soc"].get<long long>();
    if (m.contains("makespan") && m["makespan"].is_number_integer()) {
      f.makespan = m["makespan"].get<long long>();
    }
    if (m.contains("comp_time_ms") && m["comp_time_ms"].is_number()) {
      f.meta.comp_time_ms = m["comp_time_ms"].get<double>();
    }
    read_agents(root, f);
    return f;
  }

 private:
  std::string text_field(const json& root, const char* key) const {
    if (!root.contains(key)) return {};
    if (!root[key].is_string()) fail({key}, "expected a string");
    return root[key].get<std::string>();
  }

  void read_agents(const json& root, SolutionFile& f) const {
    if (!root.contains("agents") || !root["agents"].is_array())
      fail({"agents"}, "expected an array of agents");
    const json& agents = root["agents"];
    const std::size_t n = agents.size();
    f.agents = n;
    f.solution.paths.assign(n, {});
    f.starts.assign(n, Point{});
    f.goals.assign(n, Point{});
    std::vector<bool> seen(n, false);
    bool all_starts = true;
    bool all_goals = true;
    for (std::size_t k = 0; k < n; ++k) {
      const JsonPath at{"agents", std::to_string(k)};
      const json& a = agents[k];
      if (!a.is_object()) fail(at, "expected an agent object");
      std::size_t id = k;
      if (a.contains("id")) {
        if (!a["id"].is_number_integer() || a["id"].get<long long>() < 0 ||
            a["id"].get<long long>() >= static_cast<long long>(n)) {
          fail({"agents", std::to_string(k), "id"}, fmt::format("expected an id in 0..{}", n - 1));
        }
        id = a["id"].get<std::size_t>();
      }
      if (seen[id]) fail({"agents", std::to_string(k), "id"}, fmt::format("id {} given twice", id));
      seen[id] = true;
      all_starts = all_starts && a.contains("start");
      all_goals = all_goals && a.contains("goal");
      if (a.contains("start")) f.starts[id] = point(a["start"], {"agents", std::to_string(k), "start"});
      if (a.contains("goal")) f.goals[id] = point(a["goal"], {"agents", std::to_string(k), "goal"});
      if (!a.contains("path")) fail(at, "agent has no \"path\"");
      f.solution.paths[id] = path(a["path"], {"agents", std::to_string(k), "path"});
      if (a.contains("finish")) {
        const json& fin = a["finish"];
        if (!fin.is_number_integer() ||
            fin.get<long long>() + 1 != static_cast<long long>(f.solution.paths[id].size())) {
          fail({"agents", std::to_string(k), "finish"},
               fmt::format("finish must be the last path index {}", f.solution.paths[id].size() - 1));
        }
      }
    }
    // Claims are all or nothing: a partial list would read as (0,0) for the rest.
    if (!all_starts) f.starts.clear();
    if (!all_goals) f.goals.clear();
  }

  const std::string& text_;
  const std::string& name_;
  const Grid& grid_;
};

}  // namespace

SolutionFile parse_solution_json(const std::string& text, const std::string& name, const Grid& grid) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(),
                                                     text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("column"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(name, line, "invalid JSON: " + what);
  } catch (const json::exception& e) {  // e.g. out_of_range 406: a number too large (fuzzing)
    throw InputError(name, 0, std::string("invalid JSON: ") + e.what());
  }
  try {
    return JsonReader(text, name, grid).read(root);
  } catch (const json::exception& e) {  // a value of the wrong type deep in the document
    throw InputError(name, 0, std::string("unexpected JSON content: ") + e.what());
  }
}

}  // namespace tracs::detail
