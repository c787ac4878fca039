// Irregular warehouses (issue 4's "layouts you have not seen": irregular blocks and dead ends),
// for `tracs bench stress --irregular` and `tracs generate warehouse --roughen SEED`. The generator's
// warehouses are regular: every shelf block alike, every aisle open end to end. Roughening one removes some
// shelf blocks (open areas of odd shapes), grows others by random rectangles, and drops single blocked cells
// ("pillars"), which cut one-cell aisles into dead ends and split corridors. The routing graph must cope with
// all of it.
#pragma once

#include <cstdint>

#include "tracs/grid.hpp"

namespace tracs {

struct RoughLayout {
  double remove_block = 1.0 / 6;   // chance that a shelf block is taken away
  int rectangles_max = 4;          // blocked rectangles added, 0 .. this many
  int rectangle_side_max = 5;      // each 1 .. this many cells per side
  double pillar_share_max = 0.04;  // pillars: up to this share of the free cells
};

// The same map with the changes drawn from `seed`; the wall ring (blocked cells touching the
// map's edge) stays. May split the free cells into several regions.
Grid roughen(const Grid& grid, std::uint64_t seed, const RoughLayout& rough = {});

}  // namespace tracs
