// MovingAI `.scen` files (SPEC §1): `version 1`, then
// `bucket map width height sx sy gx gy optimal`, tab separated.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

struct ScenRow {
  int bucket = 0;
  std::string map;
  int map_width = 0;
  int map_height = 0;
  Point start;
  Point goal;
  double optimal = 0.0;
  int line = 0;  // where it stands in its file, for error messages
};

struct Scenario {
  std::string file;  // name used in error messages
  std::vector<ScenRow> rows;
};

// Checks syntax only; start/goal against a map are checked by make_instance().
Scenario parse_scen(std::istream& in, const std::string& name);
Scenario read_scen(const std::filesystem::path& file);
void write_scen(std::ostream& out, const std::vector<ScenRow>& rows);

}  // namespace tracs
