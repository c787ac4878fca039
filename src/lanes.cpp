#include "lanes.hpp"

namespace tracs::detail {

namespace {

// Scans lines (rows when horizontal) for runs of >= 2 free cells.
void scan_runs(const Grid& grid, bool horizontal, LaneMap& out) {
  const int lines = horizontal ? grid.height() : grid.width();
  const int along = horizontal ? grid.width() : grid.height();
  const int stride = horizontal ? 1 : grid.width();
  auto& lane_of = horizontal ? out.h_lane : out.v_lane;
  for (int l = 0; l < lines; ++l) {
    const Cell base = horizontal ? l * grid.width() : l;
    int i = 0;
    while (i < along) {
      if (!grid.is_free(base + i * stride)) {
        ++i;
        continue;
      }
      int j = i;
      while (j < along && grid.is_free(base + j * stride)) ++j;
      if (j - i >= 2) {
        const auto id = static_cast<std::int32_t>(out.lanes.size());
        out.lanes.push_back({base + i * stride, j - i, horizontal, horizontal ? kEast : kNorth});
        for (int k = i; k < j; ++k) lane_of[base + k * stride] = id;
      }
      i = j;
    }
  }
}

// One vote per lane cell. `seen` counts lane cells of the same axis earlier on the
// perpendicular line (above / left), `total` all of them on it.
int vote(int seen, int total) {
  const int after = total - seen - 1;
  if (seen <= after) return seen % 2 == 0 ? 1 : -1;
  return after % 2 == 0 ? -1 : 1;
}

}  // namespace

LaneMap find_lanes(const Grid& grid) {
  LaneMap out;
  out.h_lane.assign(grid.size(), -1);
  out.v_lane.assign(grid.size(), -1);
  scan_runs(grid, true, out);
  scan_runs(grid, false, out);
  return out;
}

int assign_directions(const Grid& grid, LaneMap& lanes, const std::vector<std::uint8_t>& bridges,
                      bool corner_rule) {
  const int w = grid.width();
  const int h = grid.height();
  std::vector<long long> score(lanes.lanes.size(), 0);
  // Horizontal lanes: counted down each column. +1 votes east (the top lane runs east).
  std::vector<int> total(static_cast<std::size_t>(w), 0);
  std::vector<int> seen(static_cast<std::size_t>(w), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (lanes.h_lane[c] >= 0) ++total[c % w];
  }
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (lanes.h_lane[c] < 0) continue;
    const int x = c % w;
    score[lanes.h_lane[c]] += vote(seen[x]++, total[x]);
  }
  // Vertical lanes: counted along each row. +1 votes north (the leftmost lane runs north).
  std::vector<int> row_total(static_cast<std::size_t>(h), 0);
  std::vector<int> row_seen(static_cast<std::size_t>(h), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (lanes.v_lane[c] >= 0) ++row_total[c / w];
  }
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (lanes.v_lane[c] < 0) continue;
    const int y = c / w;
    score[lanes.v_lane[c]] += vote(row_seen[y]++, row_total[y]);
  }
  // In the corner solver's terms, a positive score prefers travel towards +x / +y.
  for (std::size_t i = 0; i < lanes.lanes.size(); ++i) {
    if (!lanes.lanes[i].horizontal) score[i] = -score[i];
  }
  return resolve_corners(grid, lanes, score, bridges, corner_rule);
}

void orient_lane(const Grid& grid, const LaneMap& lanes, std::int32_t id,
                 const std::vector<std::uint8_t>& two_way, std::vector<std::uint8_t>& mask) {
  const Lane& lane = lanes.lanes[id];
  const Move fwd = lane.horizontal ? kEast : kSouth;  // towards higher index along the lane
  const Move back = opposite(fwd);
  const std::uint8_t axis = fwd | back;
  for (int i = 0; i < lane.length; ++i) {
    const Cell c = lane.cell(grid, i);
    std::uint8_t bits = mask[c] & static_cast<std::uint8_t>(~axis);
    if (i + 1 < lane.length && (lane.direction == fwd || (two_way[c] & fwd))) bits |= fwd;
    if (i > 0 && (lane.direction == back || (two_way[c] & back))) bits |= back;
    mask[c] = bits;
  }
}

}  // namespace tracs::detail
