// All-pairs shortest distances and next hops between the junctions of a routing graph (the
// "prepare" step of HybridRouter, see hybrid_router.hpp). It is a complete, read-only form of
// the paper's (entry, exit) route cache (sec. II-B): every graph leg becomes a lookup plus a
// walk along the edges' cell lists. Memory is J^2 * 3 bytes, so it is built only when that
// fits a cap; larger maps use A* with a lazy cache instead (graph_route_cache.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tracs/routing_graph.hpp"

namespace tracs {

class JunctionTable {
 public:
  static constexpr std::uint16_t kNoPath = 0xFFFF;

  // nullptr when J^2 * 3 bytes exceed max_bytes or a distance does not fit 16 bits.
  // Rows are independent, so `threads` only changes the speed, never the result.
  static std::unique_ptr<JunctionTable> build(const RoutingGraph& graph, std::size_t max_bytes, int threads);

  // Moves from junction index `from` to junction index `to`; -1 when unreachable.
  int distance(std::int32_t from, std::int32_t to) const {
    const std::uint16_t d = dist_[row(to) + pos_[from]];
    return d == kNoPath ? -1 : d;
  }
  // Position in out_edges(junction `from`) of the first edge of a shortest route to `to`.
  std::uint8_t next_slot(std::int32_t from, std::int32_t to) const { return hop_[row(to) + pos_[from]]; }
  std::size_t junction_count() const { return count_; }
  std::size_t bytes() const { return dist_.size() * 3; }

 private:
  // Target-major: a route towards `to` reads one row. Within it, junctions are in Morton
  // (Z-curve) order of their cells, so the junctions along a route, horizontal or vertical,
  // share cache lines; in scan order every vertical step would be another line.
  std::size_t row(std::int32_t to) const { return pos_[to] * count_; }

  std::size_t count_ = 0;
  std::vector<std::size_t> pos_;  // junction index -> position in a row
  std::vector<std::uint16_t> dist_;
  std::vector<std::uint8_t> hop_;
};

}  // namespace tracs
