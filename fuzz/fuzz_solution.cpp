// Solution bytes (text or JSON) on a fixed small map: parsed and validated, or an InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tracs::Grid grid(4, 3, {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1});
  static const tracs::Instance inst{{0, 3}, {3, 8}};
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const tracs::SolutionFile file = tracs::parse_solution(in, "fuzz.txt", grid);
    const tracs::ValidationReport r = tracs::validate_solution(grid, inst, file.solution);
    if (r.valid && !r.violations.empty()) __builtin_trap();
    if (!r.valid && r.violations.empty()) __builtin_trap();
  } catch (const tracs::InputError&) {
  }
  return 0;
}
