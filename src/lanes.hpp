// Internal to the graph builder: the straight lanes of a grid and their directions.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/graph_builder.hpp"
#include "tracs/grid.hpp"

namespace tracs::detail {

// A maximal straight run of >= 2 free cells; cells are first, first+step, ..., in +x/+y order.
struct Lane {
  Cell first = kNoCell;
  int length = 0;
  bool horizontal = true;
  Move direction = kEast;
  Cell cell(const Grid& grid, int i) const { return first + i * (horizontal ? 1 : grid.width()); }
};

struct LaneMap {
  std::vector<Lane> lanes;
  std::vector<std::int32_t> h_lane;  // per cell, -1 if in no horizontal lane
  std::vector<std::int32_t> v_lane;
  // Per lane, the representative of its corner group (lanes whose relative directions the
  // corner rule fixes; see resolve_corners). Reversing a whole group keeps every corner valid.
  std::vector<std::int32_t> group;
};

LaneMap find_lanes(const Grid& grid);

// Alternating directions (paper eqs. 1-2): a horizontal lane's cells vote, per column, by the
// parity of the number of horizontal-lane cells above (east if even) or, in the lower half of
// the column, below (west if even); vertical lanes likewise from the left (north if even) or
// the right (south if even). Lanes take the majority vote, subject to resolve_corners
// (returns its conflict count).
int assign_directions(const Grid& grid, LaneMap& lanes, const std::vector<std::uint8_t>& bridges,
                      bool corner_rule);

// Sets every lane's direction from `forward_score` (> 0 prefers +x / +y, weight = |score|),
// subject to the corner rule: a cell whose only two links are the ends of a horizontal and of
// a vertical lane (the inside corner of an L) is a dead end or a trap unless one lane enters
// and the other leaves. Each such corner fixes the relative direction of its two lanes; the
// constraints are joined with a parity union-find, and each group of linked lanes takes the
// orientation that agrees with the larger total score. Conflicting corners (odd cycles) are
// left to the strong-connectivity repair. Bridges do not count as links here (they are
// two-way): a cell whose lane goes on only into a dead-end stub is still a corner.
// Returns the number of conflicting corners.
// With `corner_rule` false every lane is its own group and simply follows its score.
int resolve_corners(const Grid& grid, LaneMap& lanes, const std::vector<long long>& forward_score,
                    const std::vector<std::uint8_t>& bridges, bool corner_rule);

// Sets the bits of `mask` along lane `id`: its direction, both directions on links that are
// flagged in `two_way` (per cell, moves whose link must stay two-way).
void orient_lane(const Grid& grid, const LaneMap& lanes, std::int32_t id,
                 const std::vector<std::uint8_t>& two_way, std::vector<std::uint8_t>& mask);

std::vector<Aisle> find_aisles(const Grid& grid, const LaneMap& lanes, const std::vector<std::uint8_t>& mask,
                               const GraphOptions& options);

}  // namespace tracs::detail
