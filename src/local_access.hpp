// The local grid legs of hybrid routing (paper sec. II-B, "Local Grid Routing"): a bounded
// breadth-first search over allowed moves (all moves cost 1, so it finds what one A* per
// candidate would, in one sweep) that collects the nearest junctions without expanding past
// them. Private to the library.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/routing_graph.hpp"

namespace tracs {

struct Access {
  Cell junction = kNoCell;
  int dist = 0;  // moves between the search origin and the junction
};

class LocalSearch {
 public:
  // forward: from `origin` along allowed moves; otherwise into `origin` along reversed ones.
  // Collects up to k junctions, nearest first (ties in discovery order). Cells beyond
  // `radius` moves are expanded only while no junction has been found, so a lane longer than
  // the radius still reaches the graph. `target` (forward only) is noted if reached without
  // passing a junction: the direct local route.
  void run(const RoutingGraph& g, Cell origin, bool forward, Cell target, int k, int radius,
           std::uint64_t& expansions);
  const std::vector<Access>& found() const { return found_; }
  int target_dist() const { return target_dist_; }
  // Appends the leg between the origin and the reached cell c: origin..c for a forward search,
  // c..origin for a reverse one (without c when skip_first; forward legs keep every cell).
  void append_leg(Cell c, bool skip_first, std::vector<Cell>& out) const;

 private:
  bool forward_ = true;
  std::vector<std::uint32_t> stamp_;
  std::vector<Cell> parent_;
  std::vector<std::int32_t> dist_;
  std::vector<Cell> queue_;
  std::vector<Access> found_;
  std::uint32_t generation_ = 0;
  int target_dist_ = -1;
};

}  // namespace tracs
