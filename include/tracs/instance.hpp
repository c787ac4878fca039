// A MAPF instance: N robots, each with a start and a goal cell on a grid (SPEC §1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/scen_io.hpp"

namespace tracs {

struct Instance {
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  std::size_t size() const { return starts.size(); }
};

// The first n rows of the scen as robots. Throws InputError naming the scen file and line when
// n exceeds the rows, a start or goal lies outside the map or on a blocked cell, two robots
// share a start or a goal, a goal is unreachable from its start, or the scen is for another
// map size.
Instance make_instance(const Grid& grid, const Scenario& scen, std::size_t n);

// n robots with distinct free starts and distinct free goals drawn from the largest connected
// free region; the same seed gives the same instance. Throws std::invalid_argument when the
// region holds fewer than n cells.
Instance random_instance(const Grid& grid, std::size_t n, std::uint64_t seed);

// Rows for a .scen file; the bucket is floor(BFS distance / 4) as in MovingAI scens.
std::vector<ScenRow> scen_rows(const Grid& grid, const Instance& inst, const std::string& map_name);

}  // namespace tracs
