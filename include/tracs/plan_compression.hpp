// Plan compression: a valid timed plan replayed as early as possible, keeping for every cell the
// order in which the robots visit it. This is the action dependency graph with which Hoenig et
// al. execute MAPF plans under delays ("Persistent and Robust Execution of MAPF Schedules in
// Warehouses", RA-L 2019), run here without delays to drop waits that no order requires.
//
// Each robot's cells (waits removed) stay the same; a robot enters its next cell once the robot
// that visited that cell before it has moved on (in the same step is fine: following). The
// original timing satisfies every such order, so every move happens no later than it did there:
// no finish step grows. Moves stay between the same cells, so allowed moves stay allowed.
#pragma once

#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

// paths[i][t]: robot i's cell at step t, all paths of the same length or ending where the robot
// stays. Replaces them by the compressed plan (trailing waits dropped) and returns true; returns
// false and leaves them alone when the replay stalls or runs longer, which a valid plan never
// does.
bool compress_plan(std::vector<std::vector<Cell>>& paths);

}  // namespace tracs
