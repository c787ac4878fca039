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

// Component label per cell (-1 for blocked); labels are 0..count-1 in scan order.
struct Components {
  std::vector<std::int32_t> label;
  std::vector<std::int32_t> size;  // cells per label
  std::int32_t largest() const;    // label of the largest region (lowest label on ties)
};
Components connected_components(const Grid& grid);

}  // namespace tracs
