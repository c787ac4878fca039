// Staging (staging.hpp): holding cells, the reversed graph, the assignment and the join.
#include "tracs/staging.hpp"

#include <algorithm>
#include <array>

#include "held_in_place.hpp"
#include "move_distances.hpp"
#include "tracs/grid_connectivity.hpp"

namespace tracs {
namespace {

bool open_3x3(const Grid& grid, Point p) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const Point q{p.x + dx, p.y + dy};
      if (!grid.contains(q) || !grid.is_free(grid.cell(q))) return false;
    }
  }
  return true;
}

// The other free cells stay one strongly connected piece per free region they form.
bool rest_connected(const RoutingGraph& graph, const std::vector<Cell>& holding) {
  const Grid& grid = graph.grid();
  std::vector<std::uint8_t> free = grid.free_mask();
  for (Cell h : holding) free[h] = 0;
  const std::vector<std::uint8_t> moves = moves_between(grid, graph.move_mask(), free);
  const Grid rest(grid.width(), grid.height(), free);
  std::int32_t regions = 0;
  bridge_moves(rest, &regions);
  return strong_components(rest, moves).count == regions;
}

// Middle cells of corridors exactly three cells wide between blocked cells (the cross aisles of
// the larger presets): the outer lanes stay streets, and a middle cell is kept only when the
// graph's lane changes let a robot both enter it from and leave it to an outer lane.
std::vector<Cell> middle_lane_cells(const RoutingGraph& graph) {
  const Grid& grid = graph.grid();
  const auto free_at = [&](int x, int y) { return grid.is_free(Point{x, y}); };
  std::vector<Cell> out;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    const Point p = grid.point(c);
    // Three wide across x, and the corridor goes on above or below (not the side of a ring).
    const auto row3 = [&](int y) { return free_at(p.x - 1, y) && free_at(p.x, y) && free_at(p.x + 1, y); };
    const auto col3 = [&](int x) { return free_at(x, p.y - 1) && free_at(x, p.y) && free_at(x, p.y + 1); };
    const bool across =
        row3(p.y) && !free_at(p.x - 2, p.y) && !free_at(p.x + 2, p.y) && (row3(p.y - 1) || row3(p.y + 1));
    const bool along =
        col3(p.x) && !free_at(p.x, p.y - 2) && !free_at(p.x, p.y + 2) && (col3(p.x - 1) || col3(p.x + 1));
    if (across == along) continue;  // neither, or a crossing of two such corridors
    const std::array<Move, 2> sides =
        across ? std::array<Move, 2>{kEast, kWest} : std::array<Move, 2>{kSouth, kNorth};
    bool in = false, leave = false;
    for (Move m : sides) {
      const Cell d = grid.step(c, m);
      leave |= (graph.moves(c) & m) != 0;
      in |= d != kNoCell && (graph.moves(d) & opposite(m)) != 0;
    }
    if (in && leave) out.push_back(c);
  }
  return out;
}

// Per cell c: the directions m whose neighbour may move to c (every move turned round).
std::vector<std::uint8_t> incoming_moves(const RoutingGraph& graph) {
  const Grid& grid = graph.grid();
  std::vector<std::uint8_t> moves(grid.size(), 0);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    for (Move m : kMoves) {
      const Cell d = grid.step(c, m);
      if (d != kNoCell && (graph.moves(d) & opposite(m))) moves[c] |= m;
    }
  }
  return moves;
}

}  // namespace

std::vector<Cell> holding_cells(const RoutingGraph& graph, int period, int period_x) {
  const Grid& grid = graph.grid();
  if (period_x <= 0) period_x = period;
  if (period < 2 || period_x < 2) return {};
  std::vector<Cell> open;  // cells whose 3x3 neighbourhood is free
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (grid.is_free(c) && open_3x3(grid, grid.point(c))) open.push_back(c);
  }
  // lattice[ry * period_x + rx]: the open cells off row ry of every `period` and off column
  // rx of every `period_x`.
  std::vector<std::vector<Cell>> lattice(static_cast<std::size_t>(period * period_x));
  for (const Cell c : open) {
    const Point p = grid.point(c);
    for (int k = 0; k < period * period_x; ++k) {
      if (p.x % period_x != k % period_x && p.y % period != k / period_x)
        lattice[static_cast<std::size_t>(k)].push_back(c);
    }
  }
  const std::vector<Cell> middle = middle_lane_cells(graph);
  // The connectivity check is the cost: try the offsets from the most cells down (ties in
  // offset order) and keep the first whose other cells stay connected, with the middle lanes
  // if they keep it so, else without them.
  std::vector<std::size_t> offsets(lattice.size());
  for (std::size_t k = 0; k < offsets.size(); ++k) offsets[k] = k;
  std::stable_sort(offsets.begin(), offsets.end(),
                   [&](std::size_t a, std::size_t b) { return lattice[a].size() > lattice[b].size(); });
  for (const std::size_t k : offsets) {
    std::vector<Cell>& cells = lattice[k];
    if (!middle.empty()) {
      std::vector<Cell> both = cells;
      both.insert(both.end(), middle.begin(), middle.end());
      std::sort(both.begin(), both.end());
      both.erase(std::unique(both.begin(), both.end()), both.end());  // the lattice may hold some
      if (rest_connected(graph, both)) return both;
    }
    if (cells.empty()) break;  // the offsets after it have no cells either
    if (rest_connected(graph, cells)) return std::move(cells);
  }
  return {};
}

RoutingGraph reversed_graph(const RoutingGraph& graph) {
  return RoutingGraph::from_moves(graph.grid(), incoming_moves(graph));
}

namespace {

// A robot whose goal is a holding cell keeps it: its backward half is empty.
void keep_goal_cells(const std::vector<std::int32_t>& slot, const Instance& inst,
                     std::vector<std::uint8_t>& taken, std::vector<Cell>& out) {
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const std::int32_t k = slot[inst.goals[i]];
    if (k < 0) continue;
    taken[static_cast<std::size_t>(k)] = 1;
    out[i] = inst.goals[i];
  }
}

// The order in which robots choose: the robot whose goal lies farthest from every lattice cell
// (fewest moves h -> goal over all of them; slot[c] < lattice) first, ties in robot order. Its
// choice matters most: the second half walks that way. In robot order the first robots took
// the cells beside the shelves that the deep goals need (warehouse-10-20-10-2-1, N = 1000,
// random-1..6: flowtime 175,304-182,693 farthest first, 188,209-198,306 in robot order;
// random-1..3 nearest first 193,541-200,251). Spare cells (held_in_place.hpp) lie everywhere
// and would make every goal near: 307x927 at 20% 63,549,344 measured from them too, 57,878,045
// from the lattice only (60,415,499 in robot order). Without a lattice, from the spare cells.
std::vector<std::size_t> choosing_order(const RoutingGraph& graph, const std::vector<std::int32_t>& slot,
                                        std::size_t lattice, const Instance& inst) {
  std::vector<Cell> sources;
  for (Cell c = 0; c < static_cast<Cell>(slot.size()); ++c) {
    if (slot[c] >= 0 && (lattice == 0 || static_cast<std::size_t>(slot[c]) < lattice)) sources.push_back(c);
  }
  const std::vector<std::int32_t> dist = moves_from_nearest(graph, sources);  // -1: none reaches it, last
  std::vector<std::size_t> order(inst.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return dist[inst.goals[a]] > dist[inst.goals[b]]; });
  return order;
}

}  // namespace

std::vector<Cell> assign_holding(const RoutingGraph& graph, const std::vector<Cell>& holding,
                                 const Instance& inst, const Termination& stop, bool in_place) {
  const Grid& grid = graph.grid();
  if (holding.size() < inst.size() && !in_place) return {};
  std::vector<std::uint8_t> taken(holding.size(), 0);
  std::vector<Cell> out(inst.size(), kNoCell);
  std::vector<std::int32_t> slot(grid.size(), -1);
  for (std::size_t k = 0; k < holding.size(); ++k) slot[holding[k]] = static_cast<std::int32_t>(k);
  keep_goal_cells(slot, inst, taken, out);
  const auto free_slots = static_cast<std::size_t>(std::count(taken.begin(), taken.end(), 0));
  if (in_place) {
    std::vector<Cell> extra;
    if (staging_detail::hold_in_place(graph, slot, free_slots, inst, stop, out, extra) >
        free_slots + extra.size())
      return {};
    for (const Cell c : extra) slot[c] = static_cast<std::int32_t>(taken.size()), taken.push_back(0);
  }
  const std::vector<std::uint8_t>& moves = graph.move_mask();
  // A cell the search reaches leads to the goal; the robot reaches it when it is in the start's
  // strongly connected component.
  const StrongComponents comp = strong_components(grid, moves);
  const std::vector<std::uint8_t> back = incoming_moves(graph);  // the searches run against the moves
  std::vector<std::uint32_t> seen(grid.size(), 0);
  std::vector<Cell> queue;
  for (const std::size_t i : choosing_order(graph, slot, holding.size(), inst)) {
    if (out[i] != kNoCell) continue;
    if (stop.time_up()) return {};
    // Breadth first from the goal against the moves, to the first free holding cell.
    const auto mark = static_cast<std::uint32_t>(i + 1);
    const std::int32_t home = comp.label[inst.starts[i]];
    queue.assign(1, inst.goals[i]);
    seen[inst.goals[i]] = mark;
    for (std::size_t head = 0; head < queue.size() && out[i] == kNoCell; ++head) {
      const Cell c = queue[head];
      const std::int32_t k = slot[c];
      if (k >= 0 && !taken[static_cast<std::size_t>(k)] && comp.label[c] == home) {
        taken[static_cast<std::size_t>(k)] = 1;
        out[i] = c;
        break;
      }
      for (Move m : kMoves) {
        if (!(back[c] & m)) continue;
        const Cell d = grid.step(c, m);
        if (seen[d] == mark) continue;
        seen[d] = mark;
        queue.push_back(d);
      }
    }
    if (out[i] == kNoCell) return {};
  }
  return out;
}

std::vector<std::vector<Cell>> join_halves(const std::vector<std::vector<Cell>>& forward,
                                           const std::vector<std::vector<Cell>>& backward) {
  std::size_t t1 = 0, t2 = 0;
  for (const auto& p : forward) t1 = std::max(t1, p.size());
  for (const auto& p : backward) t2 = std::max(t2, p.size());
  std::vector<std::vector<Cell>> joined(forward.size());
  for (std::size_t i = 0; i < forward.size(); ++i) {
    auto& p = joined[i];
    p = forward[i];
    p.resize(t1, p.back());
    std::vector<Cell> back = backward[i];
    back.resize(t2, back.back());
    // back.back() is h_i, where p ends: skip it once.
    p.insert(p.end(), back.rbegin() + 1, back.rend());
    while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
  }
  return joined;
}

}  // namespace tracs
