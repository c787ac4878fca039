// The generated warehouses of the paper (SPEC §6) by preset name.
#pragma once

#include <string>

#include "tracs/grid.hpp"

namespace tracs::harness {

// "81x125", "207x457" or "307x927"; throws std::invalid_argument for other names.
Grid preset_grid(const std::string& preset);

}  // namespace tracs::harness
