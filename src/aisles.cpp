// Aisle detection for the report: the stretches of a lane that are narrow corridors.
#include <algorithm>

#include "lanes.hpp"

namespace tracs::detail {

namespace {

// For every free cell, the length of the free run through it along rows (`along_rows`) or
// columns, saturated at 255: only "at most max_aisle_lanes" matters.
std::vector<std::uint8_t> run_lengths(const Grid& grid, bool along_rows) {
  std::vector<std::uint8_t> len(grid.size(), 0);
  const int lines = along_rows ? grid.height() : grid.width();
  const int along = along_rows ? grid.width() : grid.height();
  const int stride = along_rows ? 1 : grid.width();
  for (int l = 0; l < lines; ++l) {
    const Cell base = along_rows ? l * grid.width() : l;
    int i = 0;
    while (i < along) {
      int j = i;
      while (j < along && grid.is_free(base + j * stride)) ++j;
      const auto v = static_cast<std::uint8_t>(std::min(j - i, 255));
      for (int k = i; k < j; ++k) len[base + k * stride] = v;
      i = std::max(j, i + 1);
    }
  }
  return len;
}

Aisle make_aisle(const Grid& grid, const Lane& lane, std::int32_t id, int from, int to, int lane_index,
                 int lanes, const std::vector<std::uint8_t>& mask) {
  Aisle a;
  a.horizontal = lane.horizontal;
  a.direction = lane.direction;
  a.lane = lane_index;
  a.lanes = lanes;
  a.lane_id = id;
  const Move fwd = lane.horizontal ? kEast : kSouth;
  a.two_way = true;
  for (int i = from; i <= to; ++i) {
    const Cell c = lane.cell(grid, i);
    a.cells.push_back(c);
    if (i < to && !((mask[c] & fwd) && (mask[lane.cell(grid, i + 1)] & opposite(fwd)))) {
      a.two_way = false;
    }
  }
  if (lane.direction != fwd) std::reverse(a.cells.begin(), a.cells.end());
  return a;
}

}  // namespace

std::vector<Aisle> find_aisles(const Grid& grid, const LaneMap& lanes, const std::vector<std::uint8_t>& mask,
                               const GraphOptions& options) {
  // Free cells across a lane: columns for horizontal lanes, rows for vertical ones.
  const std::vector<std::uint8_t> across_h = run_lengths(grid, false);
  const std::vector<std::uint8_t> across_v = run_lengths(grid, true);
  std::vector<Aisle> out;
  for (std::size_t id = 0; id < lanes.lanes.size(); ++id) {
    const Lane& lane = lanes.lanes[id];
    const std::vector<std::uint8_t>& across = lane.horizontal ? across_h : across_v;
    auto narrow = [&](int i) { return across[lane.cell(grid, i)] <= options.max_aisle_lanes; };
    int i = 0;
    while (i < lane.length) {
      if (!narrow(i)) {
        ++i;
        continue;
      }
      // A corridor stretch, extended over crossings no wider than max_crossing_gap.
      const int from = i;
      int to = i;
      int j = i;
      while (j < lane.length) {
        while (j < lane.length && narrow(j)) to = j++;
        int gap = 0;
        while (j + gap < lane.length && !narrow(j + gap)) ++gap;
        if (j + gap >= lane.length || gap > options.max_crossing_gap) break;
        j += gap;
      }
      if (to - from + 1 >= options.min_aisle_length) {
        // Lane index: free cells before this one across the corridor (top or left side).
        const Cell c = lane.cell(grid, from);
        const Move back = lane.horizontal ? kNorth : kWest;
        int lane_index = 0;
        for (Cell b = grid.step(c, back); b != kNoCell; b = grid.step(b, back)) ++lane_index;
        out.push_back(
            make_aisle(grid, lane, static_cast<std::int32_t>(id), from, to, lane_index, across[c], mask));
      }
      i = to + 1;
    }
  }
  return out;
}

}  // namespace tracs::detail
