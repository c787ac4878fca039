// Scen bytes against a fixed small map: a Scenario and Instance, or an InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/instance.hpp"
#include "tracs/scen_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tracs::Grid grid(4, 3, {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1});
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const tracs::Scenario scen = tracs::parse_scen(in, "fuzz.scen");
    for (std::size_t n : {std::size_t{1}, scen.rows.size()}) {
      if (n > scen.rows.size()) continue;
      const tracs::Instance inst = tracs::make_instance(grid, scen, n);
      if (inst.size() != n) __builtin_trap();
    }
  } catch (const tracs::InputError&) {
  }
  return 0;
}
