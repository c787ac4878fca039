// The two solution formats behind parse_solution()/write_solution_*() (solution_io.hpp).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "tracs/solution_io.hpp"

namespace tracs::detail {

// lines_before: lines already consumed from `in` (for error line numbers).
SolutionFile parse_solution_text(std::istream& in, const std::string& name, const Grid& grid,
                                 int lines_before);
SolutionFile parse_solution_json(const std::string& text, const std::string& name, const Grid& grid);

// lacam3's per-robot cost: the number of leading steps before the path settles for good on its
// last cell (0 for a robot that never moves).
long long settle_step(const std::vector<Cell>& path);

}  // namespace tracs::detail
