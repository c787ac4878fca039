// Stage I of the TRACS paper (Erande & Tiwari, sec. II-A): from any occupancy grid, the
// directed routing graph whose one-way aisles rule out head-on and swap conflicts.
//
// Every maximal straight run of >= 2 free cells is a lane with one travel direction, so the
// allowed-move mask is an orientation of the grid graph: aisles between shelf rows become
// one-way aisles, and open areas a Manhattan grid of one-way streets. Parallel lanes alternate
// direction (eqs. 1-2), counted from the nearer end of the map so that the outermost lanes
// circle the map clockwise; at inside corners one lane enters and the other leaves. Links
// whose removal disconnects the map (dead-end stubs, lone corridors, single access lanes)
// stay two-way. Strong connectivity of the directed cell graph is then checked per free
// region and repaired: first by reversing lanes, then by making few lane pieces two-way.
// Design notes and measurements: docs/routing-graph.md.
#pragma once

#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct GraphOptions {
  // A straight corridor at most this many lanes wide (free cells across it) is an aisle;
  // wider free space is an open area. Only affects the aisle report, not the directions.
  int max_aisle_lanes = 4;
  // Aisles shorter than this (cells) are not reported as aisles.
  int min_aisle_length = 3;
  // Cross aisles at most this wide that cut an aisle do not split it in the report.
  int max_crossing_gap = 3;
  // Make the two lanes meeting at an inside corner one entering, one leaving (see
  // resolve_corners in src/lanes.hpp); off only to measure what it buys.
  bool corner_rule = true;
  // Repair strong connectivity (lane reversals, then two-way pieces). Without it the report
  // still says whether the result is strongly connected.
  bool repair = true;
  // Budget of trial lane reversals (each costs one SCC pass) before falling back to two-way.
  int max_flip_trials = 64;
  // Rounds of local two-way repairs (one lane piece per sink component and round) before the
  // global finish, which fixes everything in one pass but may choose longer pieces.
  int two_way_rounds = 8;
};

// A straight corridor between obstacles, one lane of it: its cells in travel order.
struct Aisle {
  std::vector<Cell> cells;  // for two-way aisles, in the lane's nominal direction
  Move direction = kEast;   // travel direction (nominal for two-way aisles)
  bool horizontal = true;
  bool two_way = false;       // every link of it is allowed both ways
  int lane = 0;               // 0 = topmost (horizontal) or leftmost (vertical) lane
  int lanes = 1;              // lanes of the corridor this aisle belongs to
  std::int32_t lane_id = -1;  // the straight run it lies on (see BuiltGraph::lane_of)
};

struct GraphReport {
  int lanes = 0;  // straight runs of >= 2 free cells, each one-way or two-way
  int aisles = 0;
  int junctions = 0;        // RoutingGraph vertices
  int edges = 0;            // RoutingGraph edges
  int one_way_cells = 0;    // free cells with some one-way link
  int two_way_cells = 0;    // free cells all of whose links are two-way (segments)
  int isolated_cells = 0;   // free cells without any free neighbour
  int open_area_cells = 0;  // free cells in no aisle
  int segments = 0;         // two-way segments (mutually exclusive resources)
  // Two-way links joining two cells that both keep one-way links, so no segment covers them
  // (RoutingEdge::two_way with no interior cells); the scheduler must guard them itself.
  int bare_two_way_links = 0;
  int bridge_links = 0;              // links kept two-way because they are bridges
  int components = 0;                // strongly connected components of the directed cell graph
  int free_components = 0;           // connected free regions of the grid
  bool strongly_connected = false;   // every free region is one strongly connected component
  int corner_conflicts = 0;          // inside corners whose lanes could not both be satisfied
  int flipped_lanes = 0;             // lanes reversed by the repair
  int two_way_repairs = 0;           // lane pieces made two-way by the repair
  std::vector<Cell> repaired_cells;  // cells whose moves the repair changed, ascending
  double build_ms = 0.0;
  // The deadline of build_routing_graph's `stop` passed before the graph was complete: the
  // BuiltGraph holds no usable graph.
  bool interrupted = false;
};

struct BuiltGraph {
  RoutingGraph graph;
  std::vector<Aisle> aisles;
  GraphReport report;
  // Per cell: the horizontal / vertical lane through it (-1 if none), for renderers and tests.
  std::vector<std::int32_t> h_lane_of;
  std::vector<std::int32_t> v_lane_of;
};

BuiltGraph build_routing_graph(const Grid& grid, const GraphOptions& options = {});
// The same under a deadline: checked between the stages (each a few linear passes over the
// cells) and inside the connectivity repair; report.interrupted says it passed.
BuiltGraph build_routing_graph(const Grid& grid, const GraphOptions& options, const Termination* stop);

}  // namespace tracs
