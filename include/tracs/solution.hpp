// A plan: one timed path per robot, and the goal variant it was made for (SPEC §1).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

enum class Variant {
  kStay,    // standard one-shot MAPF: a finished robot keeps occupying its goal
  kVanish,  // a robot leaves the floor the step it first reaches its goal
};

std::string_view to_string(Variant v);
std::optional<Variant> parse_variant(std::string_view s);

struct Solution {
  Variant variant = Variant::kStay;
  // paths[i][t] is robot i's cell at step t, for t = 0..paths[i].size()-1. Under kStay the robot
  // stays on paths[i].back() afterwards; under kVanish it is gone after its last step.
  std::vector<std::vector<Cell>> paths;
};

}  // namespace tracs
