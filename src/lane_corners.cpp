// The corner rule of resolve_corners (lanes.hpp): parity constraints between lanes.
#include <numeric>

#include "lanes.hpp"

namespace tracs::detail {

namespace {

// Union-find over lanes where each lane stores the parity of its direction relative to its
// parent: forward(a) XOR forward(b) is known for any two lanes of one set.
class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0), rank_(n, 0) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  // Root of x and the parity of x relative to it (path halving keeps parities exact).
  std::pair<std::int32_t, std::uint8_t> find(std::int32_t x) {
    std::uint8_t p = 0;
    std::int32_t r = x;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    // Second pass: point every node on the path straight at the root.
    std::uint8_t rest = p;
    while (parent_[x] != x) {
      const std::int32_t next = parent_[x];
      const std::uint8_t own = parity_[x];
      parent_[x] = r;
      parity_[x] = rest;
      rest ^= own;
      x = next;
    }
    return {r, p};
  }

  // Requires forward(a) XOR forward(b) == want; false when that contradicts earlier ones.
  bool unite(std::int32_t a, std::int32_t b, std::uint8_t want) {
    auto [ra, pa] = find(a);
    auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == want;
    if (rank_[ra] < rank_[rb]) std::swap(ra, rb);
    parent_[rb] = ra;
    parity_[rb] = pa ^ pb ^ want;
    if (rank_[ra] == rank_[rb]) ++rank_[ra];
    return true;
  }

 private:
  std::vector<std::int32_t> parent_;
  std::vector<std::uint8_t> parity_;
  std::vector<std::uint8_t> rank_;
};

}  // namespace

int resolve_corners(const Grid& grid, LaneMap& lanes, const std::vector<long long>& forward_score,
                    const std::vector<std::uint8_t>& bridges, bool corner_rule) {
  const std::size_t n = lanes.lanes.size();
  ParityUnionFind uf(n);
  int conflicts = 0;
  for (Cell c = 0; corner_rule && c < static_cast<Cell>(grid.size()); ++c) {
    const std::int32_t h = lanes.h_lane[c];
    const std::int32_t v = lanes.v_lane[c];
    if (h < 0 || v < 0) continue;
    // Links that are bridges stay two-way, so only the others count.
    auto one_way = [&](Move m) { return grid.step(c, m) != kNoCell && !(bridges[c] & m); };
    const bool west = one_way(kWest);
    const bool east = one_way(kEast);
    const bool north = one_way(kNorth);
    const bool south = one_way(kSouth);
    if (west == east || north == south) continue;  // not an end of both lanes
    // A lane enters c iff it runs forward and c is its last cell, or backward and its first.
    // enter(h) XOR enter(v) must be 1: forward(h) XOR forward(v) = 1 XOR first(h) XOR first(v).
    const std::uint8_t first_h = east ? 1 : 0;
    const std::uint8_t first_v = south ? 1 : 0;
    if (!uf.unite(h, v, static_cast<std::uint8_t>(1 ^ first_h ^ first_v))) ++conflicts;
  }
  // Per group, orientation 0 sets forward(lane) = parity(lane); orientation 1 flips all.
  std::vector<long long> agree(n, 0);  // per root: score of orientation 0 minus orientation 1
  std::vector<std::uint8_t> parity(n, 0);
  std::vector<std::int32_t>& root = lanes.group;
  root.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [r, p] = uf.find(static_cast<std::int32_t>(i));
    root[i] = r;
    parity[i] = p;
    agree[r] += p ? forward_score[i] : -forward_score[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    // On a tie the group's root lane runs east (horizontal) or north (vertical).
    const long long a = agree[root[i]];
    const bool flip = a < 0 || (a == 0 && lanes.lanes[root[i]].horizontal);
    const bool forward = (parity[i] != 0) != flip;
    Lane& lane = lanes.lanes[i];
    lane.direction = lane.horizontal ? (forward ? kEast : kWest) : (forward ? kSouth : kNorth);
  }
  return conflicts;
}

}  // namespace tracs::detail
