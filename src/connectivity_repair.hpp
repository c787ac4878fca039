// Internal to the graph builder: making the directed cell graph strongly connected.
#pragma once

#include <cstdint>
#include <vector>

#include "lanes.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/termination.hpp"

namespace tracs::detail {

// Repairs `mask` in place until every free region is one strong component, changing as
// little as it can: (1) trial reversals of whole corner groups next to source and sink
// components, kept when they lower the component count; (2) a few rounds that each make, for
// every sink component, the shortest lane piece on a link entering it two-way; (3) a global
// finish: 0-1 BFS from the largest component of each region, forwards and backwards, with
// the lane pieces of the against-direction links on the BFS trees made two-way. Two-way
// pieces end at crossings, so their inner cells form the RoutingGraph's two-way segments.
// `two_way` (per cell, moves that must stay two-way) grows with the repairs. Updates the
// repair counters of `report` and returns the final components. With `stop`, it gives up
// (returning components that may still be several) once the deadline has passed.
StrongComponents repair_connectivity(const Grid& grid, LaneMap& lanes, std::vector<std::uint8_t>& two_way,
                                     std::vector<std::uint8_t>& mask, std::int32_t regions,
                                     StrongComponents scc, const GraphOptions& options, GraphReport& report,
                                     const Termination* stop = nullptr);

}  // namespace tracs::detail
