// Grids from strings for the tests: one helper instead of a copy per test file.
#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/map_io.hpp"
#include "tracs/routing_graph.hpp"

namespace tracs::testing {

// Rows of a MovingAI map body, one string per row (all of one width).
inline Grid grid_of(const std::vector<std::string>& rows) {
  std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                     std::to_string(rows.front().size()) + "\nmap\n";
  for (const auto& r : rows) text += r + "\n";
  std::istringstream in(text);
  return parse_map(in, "test.map");
}

// The same from one string of '\n'-terminated rows.
inline Grid grid_of_lines(std::string_view lines) {
  std::vector<std::string> rows;
  while (!lines.empty()) {
    const std::size_t end = lines.find('\n');
    rows.emplace_back(lines.substr(0, end));
    lines = end == std::string_view::npos ? std::string_view{} : lines.substr(end + 1);
  }
  return grid_of(rows);
}

// A 4x3 ring around one pillar (1,1), driven clockwise, with a two-way stub column x = 3 off
// its top-right corner (2,0).
inline RoutingGraph ring_with_stub() {
  const Grid g = grid_of_lines("....\n.@..\n....\n");
  std::vector<std::uint8_t> m(g.size(), 0);
  auto at = [&](int x, int y) -> std::uint8_t& { return m[g.cell({x, y})]; };
  at(0, 0) = kEast;
  at(1, 0) = kEast;
  at(2, 0) = kSouth | kEast;
  at(2, 1) = kSouth;
  at(2, 2) = kWest;
  at(1, 2) = kWest;
  at(0, 2) = kNorth;
  at(0, 1) = kNorth;
  at(3, 0) = kWest | kSouth;
  at(3, 1) = kNorth | kSouth;
  at(3, 2) = kNorth;
  return RoutingGraph::from_moves(g, m);
}

}  // namespace tracs::testing
