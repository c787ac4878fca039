#include "tracs/routing_graph.hpp"

#include <algorithm>

namespace tracs {

namespace {

struct Degree {
  int in = 0;
  int out = 0;
  int linked = 0;  // neighbours joined by a move in either direction
  int mutual = 0;  // neighbours joined in both directions
};

Degree degree_of(const RoutingGraph& g, Cell c) {
  Degree d;
  for (Move m : kMoves) {
    const Cell n = g.grid().step(c, m);
    if (n == kNoCell) continue;
    const bool out = (g.moves(c) & m) != 0;
    const bool in = (g.moves(n) & opposite(m)) != 0;
    d.out += out;
    d.in += in;
    d.linked += (out || in);
    d.mutual += (out && in);
  }
  return d;
}

// A chain cell passes traffic straight through: one way in and one way out, or a two-way lane.
bool is_chain(const Degree& d) {
  return d.linked == 2 && ((d.in == 1 && d.out == 1) || (d.in == 2 && d.out == 2));
}

}  // namespace

RoutingGraph RoutingGraph::from_moves(const Grid& grid, std::vector<std::uint8_t> moves) {
  RoutingGraph g;
  g.grid_ = grid;
  moves.resize(grid.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    std::uint8_t clean = 0;
    if (grid.is_free(c)) {
      for (Move m : kMoves) {
        if ((moves[c] & m) && grid.step(c, m) != kNoCell) clean |= m;
      }
    }
    moves[c] = clean;
  }
  g.moves_ = std::move(moves);
  g.derive_junctions();
  g.derive_edges();
  g.derive_segments();
  return g;
}

void RoutingGraph::derive_junctions() {
  junction_index_.assign(grid_.size(), -1);
  for (Cell c = 0; c < static_cast<Cell>(grid_.size()); ++c) {
    if (grid_.is_free(c) && !is_chain(degree_of(*this, c))) {
      junction_index_[c] = static_cast<std::int32_t>(junctions_.size());
      junctions_.push_back(c);
    }
  }
}

void RoutingGraph::derive_edges() {
  edge_of_.assign(grid_.size(), -1);
  // Walks every chain leaving junction j; rings without any junction get one below.
  auto walk_from = [this](Cell j) {
    for (Move m : kMoves) {
      if (!(moves_[j] & m)) continue;
      RoutingEdge e;
      e.from = j;
      e.two_way = (moves_[grid_.step(j, m)] & opposite(m)) != 0;
      Cell prev = j;
      Cell cur = grid_.step(j, m);
      const auto id = static_cast<std::int32_t>(edges_.size());
      while (junction_index_[cur] < 0) {
        e.cells.push_back(cur);
        if (edge_of_[cur] < 0) edge_of_[cur] = id;
        Cell next = kNoCell;
        for (Move mm : kMoves) {
          const Cell n = grid_.step(cur, mm);
          if (n != kNoCell && n != prev && (moves_[cur] & mm)) next = n;
        }
        prev = cur;
        cur = next;
      }
      e.to = cur;
      edges_.push_back(std::move(e));
    }
  };
  for (std::size_t i = 0; i < junctions_.size(); ++i) walk_from(junctions_[i]);
  for (Cell c = 0; c < static_cast<Cell>(grid_.size()); ++c) {
    if (!grid_.is_free(c) || junction_index_[c] >= 0 || edge_of_[c] >= 0) continue;
    junction_index_[c] = static_cast<std::int32_t>(junctions_.size());  // ring: c is its vertex
    junctions_.push_back(c);
    walk_from(c);
  }
  out_begin_.assign(junctions_.size() + 1, 0);
  for (const auto& e : edges_) ++out_begin_[junction_index_[e.from] + 1];
  for (std::size_t i = 0; i < junctions_.size(); ++i) out_begin_[i + 1] += out_begin_[i];
  out_ids_.assign(edges_.size(), 0);
  std::vector<std::int32_t> fill(out_begin_.begin(), out_begin_.end() - 1);
  for (std::size_t id = 0; id < edges_.size(); ++id) {
    out_ids_[fill[junction_index_[edges_[id].from]]++] = static_cast<std::int32_t>(id);
  }
}

void RoutingGraph::derive_segments() {
  // Two-way cells: every link is mutual. Junctions with some one-way link are the portals of a
  // segment, not part of it, so through-traffic on a one-way aisle never needs the lock.
  segment_of_.assign(grid_.size(), -1);
  std::vector<std::uint8_t> two_way(grid_.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid_.size()); ++c) {
    if (!grid_.is_free(c)) continue;
    const Degree d = degree_of(*this, c);
    two_way[c] = d.linked > 0 && d.mutual == d.linked;
  }
  std::vector<Cell> stack;
  for (Cell s = 0; s < static_cast<Cell>(grid_.size()); ++s) {
    if (!two_way[s] || segment_of_[s] >= 0) continue;
    segment_of_[s] = segment_count_;
    stack.push_back(s);
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (Move m : kMoves) {
        const Cell n = grid_.step(c, m);
        if (n != kNoCell && two_way[n] && segment_of_[n] < 0 && allows(c, n) && allows(n, c)) {
          segment_of_[n] = segment_count_;
          stack.push_back(n);
        }
      }
    }
    ++segment_count_;
  }
}

std::span<const std::int32_t> RoutingGraph::out_edges(Cell junction) const {
  const std::int32_t j = junction_index_[junction];
  if (j < 0) return {};
  return {out_ids_.data() + out_begin_[j], static_cast<std::size_t>(out_begin_[j + 1] - out_begin_[j])};
}

std::int32_t RoutingGraph::edge_from(Cell junction, Cell next) const {
  for (std::int32_t id : out_edges(junction)) {
    const RoutingEdge& e = edges_[id];
    if ((e.cells.empty() ? e.to : e.cells.front()) == next) return id;
  }
  return -1;
}

}  // namespace tracs
