// The directed routing graph G = (V, E, w) of the TRACS paper (Erande & Tiwari, "TRACS: A
// Geometry-Aware Framework for Scalable Multi-Agent Path Finding in Warehouses", sec. II-A).
//
// Every free cell carries a mask of allowed moves (kEast | kWest | kSouth | kNorth). From any
// mask, the graph derives its vertices V (junctions: decision points) and its edges E (maximal
// chains of cells between junctions, w(e) = number of moves along the chain). A link that is
// allowed in both directions is two-way; connected two-way cells form one segment, which the
// scheduler treats as a mutually exclusive resource.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

struct RoutingEdge {
  Cell from = kNoCell;      // junction the edge leaves
  Cell to = kNoCell;        // junction the edge reaches
  std::vector<Cell> cells;  // interior cells in travel order (excludes both junctions)
  bool two_way = false;     // the reverse edge exists over the same cells
  // w(e) = l(e): moves from `from` to `to`.
  int length() const { return static_cast<int>(cells.size()) + 1; }
};

class RoutingGraph {
 public:
  RoutingGraph() = default;
  // Derives junctions, edges and two-way segments from a mask of allowed moves (one entry per
  // grid cell, 0 for blocked cells). Moves into blocked or outside cells are dropped.
  static RoutingGraph from_moves(const Grid& grid, std::vector<std::uint8_t> moves);

  const Grid& grid() const { return grid_; }
  std::uint8_t moves(Cell c) const { return moves_[c]; }
  const std::vector<std::uint8_t>& move_mask() const { return moves_; }
  // True when a robot on `from` may step to the 4-neighbour `to` (waiting is always allowed).
  // Division-free: the mask holds only moves to cells inside the grid, so a cell offset names
  // the move (rows first: on a grid one cell wide, +1 is a row).
  bool allows(Cell from, Cell to) const {
    if (static_cast<std::size_t>(from) >= moves_.size()) return false;  // kNoCell, say
    const Cell d = to - from;
    const int w = grid_.width();
    const std::uint8_t m = d == w ? kSouth : d == -w ? kNorth : d == 1 ? kEast : d == -1 ? kWest : 0;
    return (moves_[from] & m) != 0;
  }

  bool is_junction(Cell c) const { return junction_index_[c] >= 0; }
  const std::vector<Cell>& junctions() const { return junctions_; }
  std::int32_t junction_index(Cell c) const { return junction_index_[c]; }

  const std::vector<RoutingEdge>& edges() const { return edges_; }
  // Edges leaving a junction (ids into edges()).
  std::span<const std::int32_t> out_edges(Cell junction) const;
  // The edge that starts at `junction` with its first move towards `next`; -1 if none.
  std::int32_t edge_from(Cell junction, Cell next) const;
  // An edge whose interior holds c, -1 for junctions. For two-way cells, the lower id.
  std::int32_t edge_of(Cell c) const { return edge_of_[c]; }

  // Two-way segment of a cell (-1 for cells whose every link is one-way).
  std::int32_t segment_of(Cell c) const { return segment_of_[c]; }
  std::int32_t segment_count() const { return segment_count_; }
  bool is_two_way(Cell c) const { return segment_of_[c] >= 0; }

 private:
  void derive_junctions();
  void derive_edges();
  void derive_segments();

  Grid grid_;
  std::vector<std::uint8_t> moves_;
  std::vector<std::int32_t> junction_index_;
  std::vector<Cell> junctions_;
  std::vector<RoutingEdge> edges_;
  std::vector<std::int32_t> out_begin_;  // CSR over junction index
  std::vector<std::int32_t> out_ids_;
  std::vector<std::int32_t> edge_of_;
  std::vector<std::int32_t> segment_of_;
  std::int32_t segment_count_ = 0;
};

}  // namespace tracs
