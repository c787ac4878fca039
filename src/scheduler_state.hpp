// Private state of one EdgeScheduler run: flat arrays indexed by cell, edge, segment and robot,
// so each step costs O(1) per robot and allocates nothing once warm.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tracs/cell_search.hpp"
#include "tracs/edge_scheduler.hpp"

namespace tracs::sched {

inline constexpr std::int32_t kNone = -1;
inline constexpr std::int32_t kMixedKey = INT32_MIN;
inline constexpr std::int32_t kJunctionGoal =
    -2;  // goal_depth of a goal on a junction  // segment held by robots of several keys

enum class Phase : std::uint8_t { kMoving, kParked, kGone };

struct Robot {
  std::vector<Cell> route;  // cells to drive; route[pos] is the current cell
  std::int32_t pos = 0;
  Cell cell = kNoCell;
  Cell goal = kNoCell;
  Phase phase = Phase::kMoving;
  std::int32_t wait = 0;        // consecutive steps held while it had a next move
  std::int32_t reroutes = 0;    // detours and step-asides so far (bounded)
  std::int32_t edge = kNone;    // edge whose load counts this robot
  std::int32_t seg = kNone;     // two-way segment whose lock counts this robot
  std::int32_t seg_key = 0;     // its traversal key there
  Cell detour_seen = kNoCell;   // parked cell the last detour search already considered
  bool counted = false;         // its remaining route counts in State::demand
  std::int32_t holds = 0;       // loops driven instead of parking on a goal still in demand
  std::int32_t gate_loops = 0;  // loops driven while deeper goals in its aisle were pending
  std::vector<Cell> path;       // executed cells, path[t] at step t
};

// Outcome of one robot's request in the current step.
enum class Request : std::uint8_t { kNone, kHeld, kAsked, kOnStack, kVisited, kMoves, kStays };

struct State {
  State(const RoutingGraph& g, const SchedulerOptions& o);

  const RoutingGraph& graph;
  const Grid& grid;
  SchedulerOptions opt;
  std::int64_t t = 0;
  std::vector<Robot> robots;
  std::vector<std::int32_t> occ;         // robot on each cell at step t, kNone if empty
  std::vector<std::int32_t> claim;       // first claimant of the cell for t+1 (a list)
  std::vector<std::int64_t> claim_step;  // step for which `claim` is valid
  std::vector<std::int64_t> freed_step;  // step at which the cell is known free for t+1
  std::vector<Cell> free_cells;
  std::vector<std::int32_t> edge_load;     // moving robots inside each edge
  std::vector<std::int32_t> edge_cap;      // C(e)
  std::vector<std::int64_t> edge_entry;    // H(e): last step a robot entered e
  std::vector<std::int32_t> seg_inside;    // robots counted in each two-way segment
  std::vector<std::int32_t> seg_key;       // the key they share (kMixedKey when not)
  std::vector<std::int64_t> seg_ask_step;  // step of the last admission into the segment
  std::vector<std::int32_t> seg_ask_key;   // and its key
  std::vector<std::uint8_t> seg_lane;      // segment is a lane (no cell has 3+ segment links)
  std::vector<std::int32_t> penalty;       // per cell: park_penalty under parked robots
  std::vector<std::int32_t> demand;        // per cell: robots whose remaining route crosses it
  std::vector<std::int32_t> gate_begin;    // per edge: robots with goals inside it (CSR)
  std::vector<std::int32_t> gate_robots;
  std::vector<std::int32_t> goal_depth;  // per robot: index of its goal in its one-way edge
  std::vector<std::uint8_t> decision;    // per cell: more than one allowed move out
  // Per-step scratch, per robot.
  std::vector<std::int32_t> active;  // the robots moving at the start of the step, ascending
  std::vector<Cell> want;
  std::vector<Request> req;
  std::vector<std::int32_t> stack_at;
  std::vector<std::int32_t> next_claimant;
  std::vector<std::int64_t> stuck_aside;  // step at which the robot could not step aside
  std::vector<std::int32_t> stack;
  std::vector<Cell> buf;
  std::vector<Cell> buf2;
  CellSearch search;
  ScheduleStats stats;
  std::int32_t finished = 0;  // parked (stay) or gone (vanish)

  bool parked_at(Cell c) const { return occ[c] >= 0 && robots[occ[c]].phase == Phase::kParked; }
  // Edge whose interior holds c, kNone for junctions.
  std::int32_t interior_edge(Cell c) const { return graph.is_junction(c) ? kNone : graph.edge_of(c); }
};

// Admission (scheduler_admission.cpp): the paper's movement policy.
std::int32_t segment_key(State& s, std::int32_t robot, std::int32_t from_pos);
bool admit(State& s, std::int32_t robot);
void count_in(State& s, std::int32_t robot);   // edge load + segment lock for robot's cell
void count_out(State& s, std::int32_t robot);  // the reverse
void on_moved(State& s, std::int32_t robot, Cell from);

// Resolution (scheduler_resolve.cpp): rotating cycles, then cell queues from free cells.
void resolve_moves(State& s);

// Recovery (scheduler_recovery.cpp): detours, yields of parked robots, step-asides.
void try_detour(State& s, std::int32_t robot);
void yield_for(State& s, std::int32_t parked, std::int32_t blocker);
bool step_aside(State& s, std::int32_t robot, std::int32_t other);
void adopt_route(State& s, std::int32_t robot, std::vector<Cell>& route);
bool hold_loop(State& s, std::int32_t robot);

// Parking order (scheduler_gate.cpp): deepest goal in a one-way edge parks first.
void build_gates(State& s);
void apply_gate(State& s, std::int32_t robot);

// Demand (scheduler_demand.cpp): which cells robots on their way to their goals will cross.
void add_demand(State& s, std::int32_t robot);
void drop_demand(State& s, std::int32_t robot);
void advance_demand(State& s, std::int32_t robot);

}  // namespace tracs::sched
