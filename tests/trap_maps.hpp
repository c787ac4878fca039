// The hand-made traps of issue 4 as maps and instances, shared by the scheduler's own tests
// and the planner's (scheduler + configuration search).
#pragma once

#include <vector>

#include "scheduler_test_util.hpp"

namespace tracs::testutil {

// A 5x3 ring around three pillars, driven clockwise.
struct Ring {
  Grid grid = testutil::grid_from({".....", ".@@@.", "....."});
  std::vector<Cell> cells;
  RoutingGraph graph;
  Ring() {
    for (int x = 0; x < 5; ++x) cells.push_back(at(grid, x, 0));
    cells.push_back(at(grid, 4, 1));
    for (int x = 4; x >= 0; --x) cells.push_back(at(grid, x, 2));
    cells.push_back(at(grid, 0, 1));
    std::vector<std::uint8_t> m(grid.size(), 0);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      m[cells[k]] = grid.move_between(cells[k], cells[(k + 1) % cells.size()]);
    }
    graph = RoutingGraph::from_moves(grid, m);
  }
};

// Three one-way aisles (rows 0, 2, 4) joined by columns 0 (north), 5 and 11 (south).
inline RoutingGraph aisles(Grid& grid) {
  grid =
      testutil::grid_from({"............", ".@@@@.@@@@@.", "............", ".@@@@.@@@@@.", "............"});
  const std::vector<std::uint8_t> rows = {kEast, 0, kEast, 0, kWest};
  std::vector<std::uint8_t> cols(12, 0);
  cols[0] = kNorth;
  cols[5] = kSouth;
  cols[11] = kSouth;
  return RoutingGraph::from_moves(grid, testutil::street_moves(grid, rows, cols));
}

// Two clockwise rings joined by a two-way lane of four cells (row 1, x = 3..6).
inline RoutingGraph lane(Grid& grid) {
  grid = testutil::grid_from({"...@@@@...", ".@......@.", "...@@@@..."});
  std::vector<std::uint8_t> m(grid.size(), 0);
  for (int base : {0, 7}) {
    auto set = [&](int x, int y, std::uint8_t mv) { m[at(grid, base + x, y)] |= mv; };
    set(0, 0, kEast);
    set(1, 0, kEast);
    set(2, 0, kSouth);
    set(2, 1, kSouth);
    set(2, 2, kWest);
    set(1, 2, kWest);
    set(0, 2, kNorth);
    set(0, 1, kNorth);
  }
  m[at(grid, 2, 1)] |= kEast;
  m[at(grid, 7, 1)] |= kWest;
  for (int x = 3; x <= 6; ++x) m[at(grid, x, 1)] = kEast | kWest;
  return RoutingGraph::from_moves(grid, m);
}

inline Instance lane_crossing(const Grid& grid) {
  Instance inst;
  inst.starts = {at(grid, 0, 0), at(grid, 1, 0), at(grid, 0, 1),
                 at(grid, 9, 2), at(grid, 8, 2), at(grid, 9, 1)};
  inst.goals = {at(grid, 8, 0), at(grid, 9, 0), at(grid, 7, 2),
                at(grid, 1, 2), at(grid, 0, 2), at(grid, 2, 2)};
  return inst;
}

// The full ring: every cell holds a robot whose goal is `shift` cells further on.
inline Instance ring_shift(const Ring& ring, std::size_t shift) {
  Instance inst;
  const std::size_t n = ring.cells.size();
  for (std::size_t k = 0; k < n; ++k) {
    inst.starts.push_back(ring.cells[k]);
    inst.goals.push_back(ring.cells[(k + shift) % n]);
  }
  return inst;
}

// On aisles(): robot 0 starts next to its goal in the middle aisle (row 2), the others have
// goals beyond it in that one-way aisle and start behind it.
inline Instance parked_in_aisle(const Grid& grid) {
  Instance inst;
  inst.starts = {at(grid, 1, 2), at(grid, 0, 2), at(grid, 0, 3), at(grid, 0, 4)};
  inst.goals = {at(grid, 2, 2), at(grid, 8, 2), at(grid, 9, 2), at(grid, 4, 2)};
  return inst;
}

// On aisles(): ten robots whose goals fill the middle aisle, starting in the outer rows.
inline Instance goals_in_one_aisle(const Grid& grid) {
  Instance inst;
  for (int x = 1; x <= 10; ++x) {
    inst.goals.push_back(at(grid, x, 2));
    inst.starts.push_back(at(grid, 11 - x, x % 2 == 0 ? 0 : 4));
  }
  return inst;
}

}  // namespace tracs::testutil
