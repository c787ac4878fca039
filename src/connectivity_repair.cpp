#include "connectivity_repair.hpp"

#include <algorithm>
#include <deque>
#include <utility>

#include "tracs/grid_search.hpp"

namespace tracs::detail {

namespace {

// A link c -> step(c, m) that leaves its strongly connected component.
struct Link {
  Cell from;
  Move move;
};

// The three repair stages of repair_connectivity (connectivity_repair.hpp).
class Repair {
 public:
  Repair(const Grid& grid, LaneMap& lanes, std::vector<std::uint8_t>& two_way,
         std::vector<std::uint8_t>& mask, std::int32_t free_components, const Termination* stop)
      : grid_(grid), lanes_(lanes), two_way_(two_way), mask_(mask), regions_(free_components), stop_(stop) {
    // Members of each corner group, grouped by representative (CSR).
    const std::size_t n = lanes_.lanes.size();
    group_begin_.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++group_begin_[lanes_.group[i] + 1];
    for (std::size_t i = 0; i < n; ++i) group_begin_[i + 1] += group_begin_[i];
    group_members_.resize(n);
    std::vector<std::int32_t> fill(group_begin_.begin(), group_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      group_members_[fill[lanes_.group[i]]++] = static_cast<std::int32_t>(i);
    }
  }

  StrongComponents run(StrongComponents scc, const GraphOptions& options, GraphReport& report) {
    scc = flip_lanes(std::move(scc), options.max_flip_trials, report);
    scc = add_two_way(std::move(scc), options.two_way_rounds, report);
    for (int pass = 0; pass < 2 && !connected(scc) && !time_up(); ++pass) {
      scc = connect_from_roots(std::move(scc), report);
    }
    return scc;
  }

 private:
  bool connected(const StrongComponents& scc) const { return scc.count <= regions_; }
  // Checked before every SCC pass (the costly step): an interrupted repair leaves the map
  // not strongly connected, and the builder reports the interruption.
  bool time_up() const { return stop_ != nullptr && stop_->time_up(); }

  std::int32_t lane_of(const Link& l) const {
    const Cell c = l.from;
    return (l.move == kEast || l.move == kWest) ? lanes_.h_lane[c] : lanes_.v_lane[c];
  }

  // Per deficient component (a source or a sink of the condensation of a region holding
  // several components), up to `per_scc` links across its boundary, smallest components first.
  std::vector<Link> boundary_links(const StrongComponents& scc, std::size_t per_scc, bool sinks_only) const;

  // The lane piece holding a link, as lane indices [first, last]: it extends to the nearest
  // crossing cells (cells with a perpendicular lane) or the lane's ends.
  std::pair<int, int> piece(const Link& link) const;
  // Returns false when the piece was two-way already.
  bool make_two_way(const Link& link);

  // Reverses every lane of a corner group.
  void flip_group(std::int32_t group);

  StrongComponents flip_lanes(StrongComponents scc, int budget, GraphReport& report);
  StrongComponents add_two_way(StrongComponents scc, int rounds, GraphReport& report);
  StrongComponents connect_from_roots(StrongComponents scc, GraphReport& report);
  // 0-1 BFS from `root` cells over all grid links, a link costing 1 when it is not allowed in
  // the search direction; returns the cost-1 links of the BFS tree as forward links.
  std::vector<Link> against_links(const std::vector<std::uint8_t>& root, bool forward) const;

  const Grid& grid_;
  LaneMap& lanes_;
  std::vector<std::uint8_t>& two_way_;
  std::vector<std::uint8_t>& mask_;
  std::int32_t regions_;
  const Termination* stop_;
  std::vector<std::int32_t> group_begin_;
  std::vector<std::int32_t> group_members_;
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
  const Lane& lane = lanes_.lanes[lane_of(link)];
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

bool Repair::make_two_way(const Link& link) {
  const std::int32_t id = lane_of(link);
  const Lane& lane = lanes_.lanes[id];
  const Move fwd = lane.horizontal ? kEast : kSouth;
  const auto [lo, hi] = piece(link);
  bool changed = false;
  for (int i = lo; i < hi; ++i) {
    const Cell a = lane.cell(grid_, i);
    const Cell b = lane.cell(grid_, i + 1);
    changed = changed || !(two_way_[a] & fwd);
    two_way_[a] |= fwd;
    two_way_[b] |= opposite(fwd);
  }
  if (changed) orient_lane(grid_, lanes_, id, two_way_, mask_);
  return changed;
}

void Repair::flip_group(std::int32_t group) {
  for (std::int32_t i = group_begin_[group]; i < group_begin_[group + 1]; ++i) {
    const std::int32_t id = group_members_[i];
    auto& lane = lanes_.lanes[id];
    lane.direction = opposite(lane.direction);
    orient_lane(grid_, lanes_, id, two_way_, mask_);
  }
}

StrongComponents Repair::flip_lanes(StrongComponents scc, int budget, GraphReport& report) {
  // Trial reversals of the corner groups crossing the boundary of a source or sink component,
  // smallest components first; a reversal stays when it lowers the component count.
  // Each trial costs a full SCC pass and an accepted one merges at least two components, so
  // a large map with more surplus components than trials left (a maze, not a warehouse) goes
  // straight to the two-way stages.
  constexpr std::size_t kSmallMap = 1 << 16;
  std::vector<std::uint8_t> tried(lanes_.lanes.size(), 0);
  while (!connected(scc) && budget > 0 && !time_up() &&
         (grid_.size() <= kSmallMap || scc.count - regions_ <= budget)) {
    bool accepted = false;
    for (const Link& link : boundary_links(scc, 64, false)) {
      const std::int32_t group = lanes_.group[lane_of(link)];
      if (tried[group] || budget <= 0 || time_up()) continue;
      tried[group] = 1;
      --budget;
      flip_group(group);
      StrongComponents next = strong_components(grid_, mask_);
      if (next.count < scc.count) {
        scc = std::move(next);
        report.flipped_lanes += group_begin_[group + 1] - group_begin_[group];
        accepted = true;
        break;
      }
      flip_group(group);
    }
    if (!accepted) break;
  }
  return scc;
}

StrongComponents Repair::add_two_way(StrongComponents scc, int rounds, GraphReport& report) {
  // Each round makes, for every sink component, one lane piece two-way on a link entering it:
  // the sink then reaches that link's component, which already reached it, so they merge and
  // the component count drops every round. A chain of k components needs k rounds, hence
  // the bound and the global finish after it.
  for (int round = 0; round < rounds && !connected(scc) && !time_up(); ++round) {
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
        report.two_way_repairs += make_two_way(links[best]) ? 1 : 0;
      }
      i = j;
    }
    scc = strong_components(grid_, mask_);
  }
  return scc;
}

std::vector<Link> Repair::against_links(const std::vector<std::uint8_t>& root, bool forward) const {
  const std::size_t n = grid_.size();
  std::vector<std::int32_t> dist(n, -1);
  std::vector<std::uint8_t> via(n, 0);  // move from the BFS parent (forward sense)
  std::vector<std::uint8_t> cost(n, 0);
  std::deque<Cell> queue;
  for (Cell c = 0; c < static_cast<Cell>(n); ++c) {
    if (root[c]) {
      dist[c] = 0;
      queue.push_back(c);
    }
  }
  while (!queue.empty()) {
    const Cell u = queue.front();
    queue.pop_front();
    for (Move m : kMoves) {
      const Cell v = grid_.step(u, m);
      if (v == kNoCell) continue;
      // Forward: can u reach v? Backward: can v reach u?
      const bool allowed = forward ? (mask_[u] & m) != 0 : (mask_[v] & opposite(m)) != 0;
      const std::int32_t d = dist[u] + (allowed ? 0 : 1);
      if (dist[v] >= 0 && dist[v] <= d) continue;
      dist[v] = d;
      via[v] = m;
      cost[v] = allowed ? 0 : 1;
      if (allowed) {
        queue.push_front(v);
      } else {
        queue.push_back(v);
      }
    }
  }
  std::vector<Link> out;
  for (Cell v = 0; v < static_cast<Cell>(n); ++v) {
    if (cost[v])
      out.push_back({grid_.step(v, opposite(static_cast<Move>(via[v]))), static_cast<Move>(via[v])});
  }
  return out;
}

StrongComponents Repair::connect_from_roots(StrongComponents scc, GraphReport& report) {
  // Root of each region: its largest component (lowest label on ties).
  const Components regions = connected_components(grid_);
  std::vector<std::int32_t> size(static_cast<std::size_t>(scc.count), 0);
  std::vector<std::int32_t> region_of(static_cast<std::size_t>(scc.count), -1);
  for (Cell c = 0; c < static_cast<Cell>(grid_.size()); ++c) {
    if (scc.label[c] < 0) continue;
    ++size[scc.label[c]];
    region_of[scc.label[c]] = regions.label[c];
  }
  std::vector<std::int32_t> best(regions.size.size(), -1);
  for (std::int32_t s = 0; s < scc.count; ++s) {
    std::int32_t& b = best[region_of[s]];
    if (b < 0 || size[s] > size[b]) b = s;
  }
  std::vector<std::uint8_t> root(grid_.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid_.size()); ++c) {
    root[c] = scc.label[c] >= 0 && best[region_of[scc.label[c]]] == scc.label[c];
  }
  // Everything reachable from the root, then everything reaching it. The second search sees
  // the first one's repairs, which only ever add links.
  for (bool forward : {true, false}) {
    for (const Link& link : against_links(root, forward)) {
      report.two_way_repairs += make_two_way(link) ? 1 : 0;
    }
  }
  return strong_components(grid_, mask_);
}

}  // namespace

StrongComponents repair_connectivity(const Grid& grid, LaneMap& lanes, std::vector<std::uint8_t>& two_way,
                                     std::vector<std::uint8_t>& mask, std::int32_t regions,
                                     StrongComponents scc, const GraphOptions& options, GraphReport& report,
                                     const Termination* stop) {
  return Repair(grid, lanes, two_way, mask, regions, stop).run(std::move(scc), options, report);
}

}  // namespace tracs::detail
