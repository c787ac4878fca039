// A plan the validator accepts in full, at any size: every robot turns clockwise around its
// own 2x2 block of an open side x side grid (rotations of four are valid), so nothing exits
// early. Shared by the validator and solution-format benchmarks.
#pragma once

#include <cstddef>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs::bench {

struct RotatingPlan {
  Grid grid;
  Instance inst;
  Solution sol;
};

inline RotatingPlan rotating_plan(int side, int steps) {  // side even
  RotatingPlan p{
      Grid(side, side, std::vector<std::uint8_t>(static_cast<std::size_t>(side) * side, 1)), {}, {}};
  const int dx[4] = {0, 1, 1, 0};  // clockwise corners of a block
  const int dy[4] = {0, 0, 1, 1};
  for (int by = 0; by < side; by += 2) {
    for (int bx = 0; bx < side; bx += 2) {
      for (int k = 0; k < 4; ++k) {
        std::vector<Cell> path(static_cast<std::size_t>(steps));
        for (int t = 0; t < steps; ++t) {
          const int corner = (k + t) % 4;
          path[static_cast<std::size_t>(t)] = p.grid.cell({bx + dx[corner], by + dy[corner]});
        }
        p.inst.starts.push_back(path.front());
        p.inst.goals.push_back(path.back());
        p.sol.paths.push_back(std::move(path));
      }
    }
  }
  return p;
}

}  // namespace tracs::bench
