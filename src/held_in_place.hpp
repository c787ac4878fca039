// Holding in place (staging.hpp): when the lattice has fewer free holding cells than robots
// need, some robots hold their own goal instead, spare free cells become holding cells, and
// where those are not enough, robots hold their start. A robot that holds its goal goes
// straight there in the first half and sits out the second; one that holds its start sits out
// the first. Either way its cell is blocked for the others through that half, so a cell is
// taken only where blocking it cuts none of the ways the halves need (into and out of each
// holding cell, out of each start, into each goal, between them and the largest strongly
// connected piece of the rest) that the lattice left; a start, only none that the first half
// needs (into each holding cell, spare cell and held goal, out of each other start). Blocking
// only ever cuts more, so a greedy pass in a fixed order decides each candidate once: the
// dominator trees (dominator_cuts.hpp) say which cells cut nothing alone, and a sweep checks
// them together. Private to the library.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs::staging_detail {

// slot[c] >= 0 marks the holding cells; out[i] is robot i's cell so far (kNoCell: none yet).
// Goals in robot order, then spare cells (appended to `extra`), then starts (out[i] = that
// cell) are taken until the robots still without a cell are no more than `free_slots` plus
// the spare cells. Stops early when `stop` says so (polled per round). Returns the robots
// without a cell afterwards.
std::size_t hold_in_place(const RoutingGraph& graph, const std::vector<std::int32_t>& slot,
                          std::size_t free_slots, const Instance& inst, const Termination& stop,
                          std::vector<Cell>& out, std::vector<Cell>& extra);

}  // namespace tracs::staging_detail
