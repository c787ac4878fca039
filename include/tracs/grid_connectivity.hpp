// Connectivity of the 4-connected cell graph, for building and checking the routing graph of
// the TRACS paper (sec. II-A): links that are bridges of the undirected free-cell graph cannot
// be one-way without disconnecting the map, and the directed cell graph given by a move mask
// must be strongly connected on every free region.
//
// Both searches are iterative (explicit stacks): maps reach 10^6+ cells.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

// Per cell, the moves whose link is a bridge of the undirected free-cell graph (removing it
// disconnects its region). Set on both ends of each bridge; 0 for blocked cells.
// When `regions` is given, it receives the number of connected free regions.
std::vector<std::uint8_t> bridge_moves(const Grid& grid, std::int32_t* regions = nullptr);

// Strongly connected components of the directed cell graph in which c -> step(c, m) exists
// when moves[c] & m. Blocked cells get -1. Labels are 0..count-1; a label is finished before
// any label that reaches it (Tarjan order: sinks of the condensation come first).
struct StrongComponents {
  std::vector<std::int32_t> label;
  std::int32_t count = 0;
};
StrongComponents strong_components(const Grid& grid, const std::vector<std::uint8_t>& moves);

// `moves` without every move out of or into a cell where free[c] is 0.
std::vector<std::uint8_t> moves_between(const Grid& grid, std::vector<std::uint8_t> moves,
                                        const std::vector<std::uint8_t>& free);

// The cell moves[c] & m leads to, or kNoCell (also for moves into blocked cells).
inline Cell follow(const Grid& grid, const std::vector<std::uint8_t>& moves, Cell c, Move m) {
  return (moves[c] & m) ? grid.step(c, m) : kNoCell;
}

}  // namespace tracs
