// Aisle detection for the report: the stretches of a lane that are narrow corridors.
#include <algorithm>

#include "lanes.hpp"

namespace tracs::detail {

namespace {

// For every free cell, the free run through it across the given axis: its length and the
// index (x or y) where it starts. `horizontal_runs` = runs along rows.
struct Extent {
  std::vector<std::int32_t> length;
  std::vector<std::int32_t> start;
};

Extent run_extents(const Grid& grid, bool horizontal_runs) {
  Extent e;
  e.length.assign(grid.size(), 0);
  e.start.assign(grid.size(), 0);
  const int lines = horizontal_runs ? grid.height() : grid.width();
  const int along = horizontal_runs ? grid.width() : grid.height();
  const int stride = horizontal_runs ? 1 : grid.width();
  for (int l = 0; l < lines; ++l) {
    const Cell base = horizontal_runs ? l * grid.width() : l;
    int i = 0;
    while (i < along) {
      int j = i;
      while (j < along && grid.is_free(base + j * stride)) ++j;
      for (int k = i; k < j; ++k) {
        e.length[base + k * stride] = j - i;
        e.start[base + k * stride] = i;
      }
      i = std::max(j, i + 1);
    }
  }
  return e;
}

Aisle make_aisle(const Grid& grid, const Lane& lane, std::int32_t id, int from, int to,
                 int lane_index, int lanes, const std::vector<std::uint8_t>& mask) {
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

std::vector<Aisle> find_aisles(const Grid& grid, const LaneMap& lanes,
                               const std::vector<std::uint8_t>& mask, const GraphOptions& options) {
  const Extent across_h = run_extents(grid, false);  // vertical runs: width of a horizontal aisle
  const Extent across_v = run_extents(grid, true);
  std::vector<Aisle> out;
  for (std::size_t id = 0; id < lanes.lanes.size(); ++id) {
    const Lane& lane = lanes.lanes[id];
    const Extent& across = lane.horizontal ? across_h : across_v;
    auto narrow = [&](int i) {
      return across.length[lane.cell(grid, i)] <= options.max_aisle_lanes;
    };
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
        const Cell c = lane.cell(grid, from);
        const Point p = grid.point(c);
        const int lane_index = (lane.horizontal ? p.y : p.x) - across.start[c];
        out.push_back(make_aisle(grid, lane, static_cast<std::int32_t>(id), from, to, lane_index,
                                 across.length[c], mask));
      }
      i = to + 1;
    }
  }
  return out;
}

}  // namespace tracs::detail
