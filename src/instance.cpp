#include "tracs/instance.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_map>

#include "tracs/grid_search.hpp"
#include "tracs/input_error.hpp"
#include "tracs/rng.hpp"

namespace tracs {

namespace {

Cell checked_cell(const Grid& grid, Point p, const char* what, const Scenario& scen, const ScenRow& row) {
  if (!grid.contains(p)) {
    throw InputError(
        scen.file, row.line,
        fmt::format("{} ({},{}) is outside the {}x{} map", what, p.x, p.y, grid.width(), grid.height()));
  }
  if (!grid.is_free(p)) {
    throw InputError(scen.file, row.line, fmt::format("{} ({},{}) is on a blocked cell", what, p.x, p.y));
  }
  return grid.cell(p);
}

}  // namespace

Instance make_instance(const Grid& grid, const Scenario& scen, std::size_t n) {
  if (n > scen.rows.size()) {
    throw InputError(scen.file, 0,
                     fmt::format("{} robots asked but the scen holds only {}", n, scen.rows.size()));
  }
  const Components comp = connected_components(grid);
  Instance inst;
  std::unordered_map<Cell, std::size_t> start_of;
  std::unordered_map<Cell, std::size_t> goal_of;
  for (std::size_t i = 0; i < n; ++i) {
    const ScenRow& row = scen.rows[i];
    if (row.map_width != grid.width() || row.map_height != grid.height()) {
      throw InputError(scen.file, row.line,
                       fmt::format("row is for a {}x{} map but the map is {}x{}", row.map_width,
                                   row.map_height, grid.width(), grid.height()));
    }
    const Cell s = checked_cell(grid, row.start, "start", scen, row);
    const Cell g = checked_cell(grid, row.goal, "goal", scen, row);
    if (auto [it, fresh] = start_of.emplace(s, i); !fresh) {
      throw InputError(
          scen.file, row.line,
          fmt::format("robots {} and {} share the start ({},{})", it->second, i, row.start.x, row.start.y));
    }
    if (auto [it, fresh] = goal_of.emplace(g, i); !fresh) {
      throw InputError(
          scen.file, row.line,
          fmt::format("robots {} and {} share the goal ({},{})", it->second, i, row.goal.x, row.goal.y));
    }
    if (comp.label[s] != comp.label[g]) {
      throw InputError(scen.file, row.line,
                       fmt::format("goal ({},{}) is unreachable from start ({},{})", row.goal.x, row.goal.y,
                                   row.start.x, row.start.y));
    }
    inst.starts.push_back(s);
    inst.goals.push_back(g);
  }
  return inst;
}

Instance random_instance(const Grid& grid, std::size_t n, std::uint64_t seed) {
  const Components comp = connected_components(grid);
  const std::int32_t region = comp.largest();
  std::vector<Cell> cells;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (region >= 0 && comp.label[c] == region) cells.push_back(c);
  }
  if (cells.size() < n) {
    throw std::invalid_argument(
        fmt::format("{} robots asked but the largest free region has only {} cells", n, cells.size()));
  }
  Rng rng(seed);
  Instance inst;
  rng.shuffle(cells);
  inst.starts.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(n));
  rng.shuffle(cells);
  inst.goals.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(n));
  return inst;
}

std::vector<ScenRow> scen_rows(const Grid& grid, const Instance& inst, const std::string& map_name) {
  std::vector<ScenRow> rows;
  GridDistance distance(grid);  // one search per robot, not a BFS over the whole map
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const int d = distance(inst.starts[i], inst.goals[i]);
    ScenRow r;
    r.bucket = d / 4;
    r.map = map_name;
    r.map_width = grid.width();
    r.map_height = grid.height();
    r.start = grid.point(inst.starts[i]);
    r.goal = grid.point(inst.goals[i]);
    r.optimal = d;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace tracs
