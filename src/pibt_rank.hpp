// The candidate order shared by PIBT (pibt.cpp) and safe parking (parking_pibt.cpp): a robot's
// next cells (at most four moves, then staying), closest to its goal first; among equals, a
// cell nobody stands on now, then a fixed random order per cell.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tracs {

struct Candidates {
  std::array<std::int32_t, 5> cell{};
  std::array<std::uint32_t, 5> cost{};
  std::size_t count = 0;
};

// Indices into c, best first. occ: per cell, the robot standing there now (-1: none).
inline std::array<std::size_t, 5> rank_candidates(const Candidates& c, const std::vector<std::int32_t>& occ,
                                                  const std::vector<double>& tie) {
  std::array<std::size_t, 5> idx{0, 1, 2, 3, 4};
  const auto before = [&](std::size_t a, std::size_t b) {
    if (c.cost[a] != c.cost[b]) return c.cost[a] < c.cost[b];
    const bool oa = occ[c.cell[a]] >= 0, ob = occ[c.cell[b]] >= 0;
    if (oa != ob) return ob;
    return tie[c.cell[a]] < tie[c.cell[b]];
  };
  // Insertion sort of at most five (std::sort here trips GCC 12's -Warray-bounds under ASan).
  for (std::size_t k = 1; k < c.count; ++k) {
    for (std::size_t e = k; e > 0 && before(idx[e], idx[e - 1]); --e) std::swap(idx[e], idx[e - 1]);
  }
  return idx;
}

}  // namespace tracs
