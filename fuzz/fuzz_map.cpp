// Any byte string is either a map or an InputError; nothing else may escape or crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const tracs::Grid g = tracs::parse_map(in, "fuzz.map");
    std::ostringstream out;
    tracs::write_map(out, g);  // what we parse we can write and parse again to the same grid
    std::istringstream back(out.str());
    const tracs::Grid h = tracs::parse_map(back, "round-trip.map");
    if (h.width() != g.width() || h.height() != g.height() || h.free_count() != g.free_count()) {
      __builtin_trap();
    }
  } catch (const tracs::InputError&) {
  }
  return 0;
}
