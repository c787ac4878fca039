#include "tracs/graph_builder.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "lanes.hpp"
#include "tracs/grid_connectivity.hpp"
#include "tracs/grid_search.hpp"

namespace tracs {

namespace {

using detail::LaneMap;

// A link c -> step(c, m) that leaves its strongly connected component.
struct Link {
  Cell from;
  Move move;
};

// Repairs strong connectivity in place: lane reversals while they merge components, then
// two-way lane pieces, each of which merges at least two components.
class Repair {
 public:
  Repair(const Grid& grid, LaneMap& lanes, std::vector<std::uint8_t>& two_way,
         std::vector<std::uint8_t>& mask, std::int32_t free_components)
      : grid_(grid), lanes_(lanes), two_way_(two_way), mask_(mask), regions_(free_components) {}

  StrongComponents run(StrongComponents scc, const GraphOptions& options, GraphReport& report) {
    scc = flip_lanes(std::move(scc), options.max_flip_trials, report);
    return add_two_way(std::move(scc), report);
  }

 private:
  bool connected(const StrongComponents& scc) const { return scc.count <= regions_; }

  std::int32_t lane_of(const Link& l) const {
    const Cell c = l.from;
    return (l.move == kEast || l.move == kWest) ? lanes_.h_lane[c] : lanes_.v_lane[c];
  }

  // Per deficient component (a source or a sink of the condensation of a region holding
  // several components), up to `per_scc` links across its boundary, smallest components first.
  std::vector<Link> boundary_links(const StrongComponents& scc, std::size_t per_scc,
                                   bool sinks_only) const;

  // The lane piece holding a link, as lane indices [first, last]: it extends to the nearest
  // crossing cells (cells with a perpendicular lane) or the lane's ends.
  std::pair<int, int> piece(const Link& link) const;
  void make_two_way(const Link& link);

  StrongComponents flip_lanes(StrongComponents scc, int budget, GraphReport& report);
  StrongComponents add_two_way(StrongComponents scc, GraphReport& report);

  const Grid& grid_;
  LaneMap& lanes_;
  std::vector<std::uint8_t>& two_way_;
  std::vector<std::uint8_t>& mask_;
  std::int32_t regions_;
};

std::vector<Link> Repair::boundary_links(const StrongComponents& scc, std::size_t per_scc,
                                         bool sinks_only) const {
  const auto k = static_cast<std::size_t>(scc.count);
  std::vector<std::uint8_t> has_in(k, 0);
  std::vector<std::uint8_t> has_out(k, 0);
  std::vector<std::int32_t> size(k, 0);
  const auto n = static_cast<Cell>(grid_.size());
  for (Cell c = 0; c < n; ++c) {
    if (scc.label[c] < 0) continue;
    ++size[scc.label[c]];
    for (Move m : kMoves) {
      const Cell d = follow(grid_, mask_, c, m);
      if (d != kNoCell && scc.label[d] != scc.label[c]) {
        has_out[scc.label[c]] = 1;
        has_in[scc.label[d]] = 1;
      }
    }
  }
  // A component with neither in- nor out-links is a whole region: nothing to repair.
  auto sink = [&](std::int32_t s) { return has_in[s] && !has_out[s]; };
  auto source = [&](std::int32_t s) { return has_out[s] && !has_in[s]; };
  std::vector<std::vector<Link>> per(k);
  for (Cell c = 0; c < n; ++c) {
    if (scc.label[c] < 0) continue;
    for (Move m : kMoves) {
      const Cell d = follow(grid_, mask_, c, m);
      if (d == kNoCell || scc.label[d] == scc.label[c]) continue;
      if (sink(scc.label[d]) && per[scc.label[d]].size() < per_scc) {
        per[scc.label[d]].push_back({c, m});
      }
      if (!sinks_only && source(scc.label[c]) && per[scc.label[c]].size() < per_scc) {
        per[scc.label[c]].push_back({c, m});
      }
    }
  }
  std::vector<std::int32_t> order;
  for (std::size_t s = 0; s < k; ++s) {
    if (!per[s].empty()) order.push_back(static_cast<std::int32_t>(s));
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return size[a] < size[b]; });
  std::vector<Link> out;
  for (std::int32_t s : order) out.insert(out.end(), per[s].begin(), per[s].end());
  return out;
}

std::pair<int, int> Repair::piece(const Link& link) const {
  const detail::Lane& lane = lanes_.lanes[lane_of(link)];
  const int stride = lane.horizontal ? 1 : grid_.width();
  const int a = (link.from - lane.first) / stride;
  const int b = (grid_.step(link.from, link.move) - lane.first) / stride;
  int lo = std::min(a, b);
  int hi = std::max(a, b);
  const auto& cross = lane.horizontal ? lanes_.v_lane : lanes_.h_lane;
  while (lo > 0 && cross[lane.cell(grid_, lo)] < 0) --lo;
  while (hi + 1 < lane.length && cross[lane.cell(grid_, hi)] < 0) ++hi;
  return {lo, hi};
}

void Repair::make_two_way(const Link& link) {
  const std::int32_t id = lane_of(link);
  const detail::Lane& lane = lanes_.lanes[id];
  const Move fwd = lane.horizontal ? kEast : kSouth;
  const auto [lo, hi] = piece(link);
  for (int i = lo; i < hi; ++i) {
    two_way_[lane.cell(grid_, i)] |= fwd;
    two_way_[lane.cell(grid_, i + 1)] |= opposite(fwd);
  }
  detail::orient_lane(grid_, lanes_, id, two_way_, mask_);
}

StrongComponents Repair::flip_lanes(StrongComponents scc, int budget, GraphReport& report) {
  std::vector<std::uint8_t> tried(lanes_.lanes.size(), 0);
  while (!connected(scc) && budget > 0) {
    bool accepted = false;
    for (const Link& link : boundary_links(scc, 4, false)) {
      const std::int32_t id = lane_of(link);
      if (id < 0 || tried[id] || budget <= 0) continue;
      tried[id] = 1;
      --budget;
      auto& lane = lanes_.lanes[id];
      lane.direction = opposite(lane.direction);
      detail::orient_lane(grid_, lanes_, id, two_way_, mask_);
      StrongComponents next = strong_components(grid_, mask_);
      if (next.count < scc.count) {
        scc = std::move(next);
        ++report.flipped_lanes;
        accepted = true;
        break;
      }
      lane.direction = opposite(lane.direction);
      detail::orient_lane(grid_, lanes_, id, two_way_, mask_);
    }
    if (!accepted) break;
  }
  return scc;
}

StrongComponents Repair::add_two_way(StrongComponents scc, GraphReport& report) {
  // Each round makes, for every sink component, one lane piece two-way on a link entering it:
  // the sink then reaches that link's component, which already reached it, so they merge and
  // the component count drops every round. Pieces end at crossings to stay short.
  const std::int32_t bound = scc.count;
  for (std::int32_t round = 0; round < bound && !connected(scc); ++round) {
    const std::vector<Link> links = boundary_links(scc, 8, true);
    std::vector<std::uint8_t> done(static_cast<std::size_t>(scc.count), 0);
    std::size_t i = 0;
    while (i < links.size()) {
      const std::int32_t sink = scc.label[grid_.step(links[i].from, links[i].move)];
      // Among this sink's candidate links (contiguous in `links`), the shortest piece.
      std::size_t best = i;
      int best_len = 0;
      std::size_t j = i;
      for (; j < links.size() && scc.label[grid_.step(links[j].from, links[j].move)] == sink; ++j) {
        const int len = piece(links[j]).second - piece(links[j]).first;
        if (j == i || len < best_len) best = j, best_len = len;
      }
      if (!done[sink]) {
        done[sink] = 1;
        make_two_way(links[best]);
        ++report.two_way_repairs;
      }
      i = j;
    }
    scc = strong_components(grid_, mask_);
  }
  return scc;
}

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
  }
}

}  // namespace

BuiltGraph build_routing_graph(const Grid& grid, const GraphOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  BuiltGraph built;
  GraphReport& report = built.report;
  LaneMap lanes = detail::find_lanes(grid);
  detail::assign_directions(grid, lanes);
  std::vector<std::uint8_t> two_way = bridge_moves(grid);
  report.bridge_links = count_bits(two_way) / 2;
  std::vector<std::uint8_t> mask(grid.size(), 0);
  for (std::size_t id = 0; id < lanes.lanes.size(); ++id) {
    detail::orient_lane(grid, lanes, static_cast<std::int32_t>(id), two_way, mask);
  }
  const auto regions = static_cast<std::int32_t>(connected_components(grid).size.size());
  StrongComponents scc = strong_components(grid, mask);
  if (options.repair && scc.count > regions) {
    const std::vector<std::uint8_t> before = mask;
    scc = Repair(grid, lanes, two_way, mask, regions).run(std::move(scc), options, report);
    for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
      if (mask[c] != before[c]) report.repaired_cells.push_back(c);
    }
  }
  report.lanes = static_cast<int>(lanes.lanes.size());
  report.components = scc.count;
  report.free_components = regions;
  report.strongly_connected = scc.count == regions;
  built.aisles = detail::find_aisles(grid, lanes, mask, options);
  built.graph = RoutingGraph::from_moves(grid, mask);
  built.h_lane_of = std::move(lanes.h_lane);
  built.v_lane_of = std::move(lanes.v_lane);
  fill_report(grid, built, report);
  report.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return built;
}

}  // namespace tracs
