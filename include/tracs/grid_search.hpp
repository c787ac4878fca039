// Plain searches on the undirected 4-connected grid: the reference distances of SPEC §2
// (path quality, lower bound) and the connected free regions.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

inline constexpr std::int32_t kUnreachable = -1;

// BFS distance from source to every cell (kUnreachable for blocked or cut-off cells).
std::vector<std::int32_t> bfs_distances(const Grid& grid, Cell source);

// One BFS distance at a time, by A* with the Manhattan heuristic (exact on the 4-connected
// grid, and on warehouse maps it expands little more than the path): the metrics need one
// start-goal distance per robot, and a full BFS per robot is O(N x cells), minutes at
// N = 20,000 on 307x927. Reuses its arrays between calls.
class GridDistance {
 public:
  explicit GridDistance(const Grid& grid);
  // kUnreachable when a or b is blocked or they lie in different regions.
  std::int32_t operator()(Cell a, Cell b);

 private:
  const Grid* grid_;
  std::vector<std::int32_t> g_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
  struct Entry {
    std::int32_t f, g;
    Cell cell;
  };
  std::vector<Entry> heap_;
};

// Component label per cell (-1 for blocked); labels are 0..count-1 in scan order.
struct Components {
  std::vector<std::int32_t> label;
  std::vector<std::int32_t> size;  // cells per label
  std::int32_t largest() const;    // label of the largest region (lowest label on ties)
};
Components connected_components(const Grid& grid);

}  // namespace tracs
