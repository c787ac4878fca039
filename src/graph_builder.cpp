#include "tracs/graph_builder.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "connectivity_repair.hpp"
#include "lanes.hpp"
#include "tracs/grid_connectivity.hpp"

namespace tracs {

namespace {

int count_bits(const std::vector<std::uint8_t>& v) {
  int n = 0;
  for (std::uint8_t b : v) n += __builtin_popcount(b);
  return n;
}

void fill_report(const Grid& grid, const BuiltGraph& built, GraphReport& r) {
  const RoutingGraph& g = built.graph;
  r.aisles = static_cast<int>(built.aisles.size());
  r.junctions = static_cast<int>(g.junctions().size());
  r.edges = static_cast<int>(g.edges().size());
  r.segments = g.segment_count();
  std::vector<std::uint8_t> in_aisle(grid.size(), 0);
  for (const Aisle& a : built.aisles) {
    for (Cell c : a.cells) in_aisle[c] = 1;
  }
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    bool linked = false;
    for (Move m : kMoves) linked = linked || grid.step(c, m) != kNoCell;
    if (!linked) {
      ++r.isolated_cells;
    } else if (g.is_two_way(c)) {
      ++r.two_way_cells;
    } else {
      ++r.one_way_cells;
    }
    if (!in_aisle[c]) ++r.open_area_cells;
    // Two-way links between cells that are both outside segments (counted once, east/south).
    for (Move m : {kEast, kSouth}) {
      const Cell n = grid.step(c, m);
      if (n != kNoCell && g.allows(c, n) && g.allows(n, c) && !g.is_two_way(c) && !g.is_two_way(n)) {
        ++r.bare_two_way_links;
      }
    }
  }
}

}  // namespace

BuiltGraph build_routing_graph(const Grid& grid, const GraphOptions& options) {
  return build_routing_graph(grid, options, nullptr);
}

BuiltGraph build_routing_graph(const Grid& grid, const GraphOptions& options, const Termination* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  BuiltGraph built;
  GraphReport& report = built.report;
  // Each stage is one or a few linear passes over the cells; the deadline is checked between
  // them (and inside the repair, before each SCC pass).
  auto interrupted = [&] {
    if (stop == nullptr || !stop->time_up()) return false;
    report.interrupted = true;
    report.build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
  };
  detail::LaneMap lanes = detail::find_lanes(grid);
  if (interrupted()) return built;
  std::int32_t regions = 0;
  std::vector<std::uint8_t> two_way = bridge_moves(grid, &regions);
  if (interrupted()) return built;
  report.corner_conflicts = detail::assign_directions(grid, lanes, two_way, options.corner_rule);
  report.bridge_links = count_bits(two_way) / 2;
  std::vector<std::uint8_t> mask(grid.size(), 0);
  for (std::size_t id = 0; id < lanes.lanes.size(); ++id) {
    detail::orient_lane(grid, lanes, static_cast<std::int32_t>(id), two_way, mask);
  }
  if (interrupted()) return built;
  StrongComponents scc = strong_components(grid, mask);
  if (interrupted()) return built;
  if (options.repair && scc.count > regions) {
    const std::vector<std::uint8_t> before = mask;
    scc = detail::repair_connectivity(grid, lanes, two_way, mask, regions, std::move(scc), options, report,
                                      stop);
    if (interrupted()) return built;
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      if (mask[c] != before[c]) report.repaired_cells.push_back(c);
    }
  }
  report.lanes = static_cast<int>(lanes.lanes.size());
  report.components = scc.count;
  report.free_components = regions;
  report.strongly_connected = scc.count == regions;
  built.aisles = detail::find_aisles(grid, lanes, mask, options);
  if (interrupted()) return built;
  built.graph = RoutingGraph::from_moves(grid, std::move(mask));
  if (interrupted()) return built;
  built.h_lane_of = std::move(lanes.h_lane);
  built.v_lane_of = std::move(lanes.v_lane);
  fill_report(grid, built, report);
  report.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return built;
}

}  // namespace tracs
