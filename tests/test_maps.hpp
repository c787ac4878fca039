// Grids from strings for the tests: one helper instead of a copy per test file.
#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/map_io.hpp"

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

}  // namespace tracs::testing
