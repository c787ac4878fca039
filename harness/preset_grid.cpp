#include "preset_grid.hpp"

#include "tracs/warehouse_generator.hpp"

namespace tracs::harness {

Grid preset_grid(const std::string& preset) { return generate_warehouse(warehouse_preset(preset)); }

}  // namespace tracs::harness
