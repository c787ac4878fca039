#include "preset_grid.hpp"

#include <stdexcept>

namespace tracs::harness {

// TEMPORARY until the warehouse generator (foundation branch) is merged.
Grid preset_grid(const std::string& preset) {
  throw std::invalid_argument("warehouse preset '" + preset +
                              "' needs the warehouse generator, not merged yet; use --map");
}

}  // namespace tracs::harness
