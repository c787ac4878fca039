// The movement policy of the paper's Algorithm 2: L(e,t) < C(e), the destination junction
// available, t - H(e) >= Delta, and two-way segments held by one direction of travel at a time.
#include "scheduler_state.hpp"

namespace tracs::sched {

namespace {

// A robot about to leave edge e this step frees a place in it: full rings then still rotate.
bool head_leaves(const State& s, std::int32_t e) {
  const RoutingEdge& edge = s.graph.edges()[e];
  for (Cell end : {edge.cells.back(), edge.cells.front()}) {
    const std::int32_t r = s.occ[end];
    if (r >= 0 && s.want[r] != kNoCell && s.interior_edge(s.want[r]) != e) return true;
  }
  return false;
}

bool edge_has_room(const State& s, std::int32_t e) {
  return s.edge_load[e] - (head_leaves(s, e) ? 1 : 0) < s.edge_cap[e];
}

}  // namespace

// Robots sharing a key cross the segment the same way: the key is the cell they leave it by,
// or (for robots that end inside it) the cell they enter it by, in a separate range. A robot
// that leaves by the cell it entered turns around inside: its key is its own, so it is alone.
std::int32_t segment_key(State& s, std::int32_t robot, std::int32_t from_pos) {
  const Robot& r = s.robots[robot];
  const std::int32_t seg = s.graph.segment_of(r.route[from_pos]);
  std::int32_t k = from_pos;
  const auto n = static_cast<std::int32_t>(r.route.size());
  while (k + 1 < n && s.graph.segment_of(r.route[k + 1]) == seg) ++k;
  const auto cells = static_cast<std::int32_t>(s.grid.size());
  if (k + 1 < n) {
    return (k > from_pos && r.route[k] == r.route[from_pos]) ? -2 - cells - robot : r.route[k];
  }
  return -2 - r.route[from_pos];
}

bool admit(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  const Cell next = s.want[robot];
  const std::int32_t seg = s.graph.segment_of(next);
  if (seg >= 0 && s.seg_lane[seg] && seg != s.graph.segment_of(r.cell)) {
    // Never waived: two directions in one lane would meet head-on.
    const std::int32_t key = segment_key(s, robot, r.pos + 1);
    if (s.seg_inside[seg] > 0 && s.seg_key[seg] != key) return false;
    // Robots admitted earlier in this step count too, whether or not they get to move.
    if (s.seg_ask_step[seg] == s.t && s.seg_ask_key[seg] != key) return false;
    s.seg_ask_step[seg] = s.t;
    s.seg_ask_key[seg] = key;
  }
  if (r.wait >= s.opt.waiver_wait) {
    ++s.stats.waivers;
    return true;
  }
  const std::int32_t e = s.interior_edge(next);
  if (e >= 0 && e != r.edge) {
    if (!edge_has_room(s, e)) return false;
    if (s.opt.headway > 0 && s.t - s.edge_entry[e] < s.opt.headway) return false;
  }
  if (s.graph.is_junction(next) && r.pos + 2 < static_cast<std::int32_t>(r.route.size())) {
    // Junction reservation: enter only when the aisle beyond has room, so the junction
    // never holds a robot that cannot go on.
    const std::int32_t beyond = s.interior_edge(r.route[r.pos + 2]);
    if (beyond >= 0 && beyond != e && !edge_has_room(s, beyond)) return false;
  }
  return true;
}

void count_in(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  r.edge = s.interior_edge(r.cell);
  if (r.edge >= 0) ++s.edge_load[r.edge];
  r.seg = s.graph.segment_of(r.cell);
  if (r.seg >= 0) {
    r.seg_key = segment_key(s, robot, r.pos);
    if (s.seg_inside[r.seg]++ == 0) {
      s.seg_key[r.seg] = r.seg_key;
    } else if (s.seg_key[r.seg] != r.seg_key) {
      s.seg_key[r.seg] = kMixedKey;
    }
  }
}

void count_out(State& s, std::int32_t robot) {
  Robot& r = s.robots[robot];
  if (r.edge >= 0) --s.edge_load[r.edge];
  r.edge = kNone;
  if (r.seg >= 0) --s.seg_inside[r.seg];
  r.seg = kNone;
}

void on_moved(State& s, std::int32_t robot, Cell from) {
  Robot& r = s.robots[robot];
  const std::int32_t e = s.interior_edge(r.cell);
  if (e != r.edge) {
    if (r.edge >= 0) --s.edge_load[r.edge];
    if (e >= 0) {
      ++s.edge_load[e];
      s.edge_entry[e] = s.t;
    }
    r.edge = e;
  }
  const std::int32_t seg = s.graph.segment_of(r.cell);
  if (seg != s.graph.segment_of(from) || seg != r.seg) {
    if (r.seg >= 0) --s.seg_inside[r.seg];
    r.seg = kNone;
    if (seg >= 0) {
      r.seg = seg;
      r.seg_key = segment_key(s, robot, r.pos);
      if (s.seg_inside[seg]++ == 0) {
        s.seg_key[seg] = r.seg_key;
      } else if (s.seg_key[seg] != r.seg_key) {
        s.seg_key[seg] = kMixedKey;
      }
    }
  }
}

}  // namespace tracs::sched
