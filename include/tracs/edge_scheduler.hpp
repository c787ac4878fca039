// Edge-based traffic coordination, stage III of the TRACS paper (Erande & Tiwari, "TRACS: A
// Geometry-Aware Framework for Scalable Multi-Agent Path Finding in Warehouses", sec. II-C,
// Algorithm 2): collision-unaware routes in, a collision-free timed execution out.
//
// Each step every robot asks for the next cell of its route. The paper's movement policy
// admits it: edge capacity C(e) = max(1, floor(rho * l(e))), headway Delta between entries to
// one edge, a junction reservation (a robot enters a junction only if the aisle it leaves into
// has room, so junctions never hold a robot that cannot go on), and two-way segments as
// mutually exclusive resources (one direction of travel at a time). Competing requests for a
// cell form that cell's queue: the longest-waiting robot first, then the lowest id. Moves are
// resolved as dependency chains ("I move if my target is free or its occupant moves"), so
// robots follow each other and full rings of three or more cells rotate; swaps never happen.
//
// Deadlock freedom in practice: capacity, headway and junction rules are waived for a robot
// held by them for `waiver_wait` steps; robots detour around parked robots when it is cheap;
// a parked robot (stay) whose goal another robot must cross leaves on a loop and comes back;
// two robots facing each other make one step aside; a watchdog ends anything left with a
// status that names robots, cells and the step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracs/instance.hpp"
#include "tracs/plan_status.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/solution.hpp"
#include "tracs/termination.hpp"

namespace tracs {

struct SchedulerOptions {
  Variant variant = Variant::kStay;
  double rho = 1.0;                    // capacity ratio of C(e), in (0, 1]
  int headway = 0;                     // Delta: steps between two entries to the same edge
  int waiver_wait = 6;                 // a robot held this long by capacity/headway/junction ignores them
  bool detours = true;                 // re-route around parked robots ahead when cheaper than evicting
  int lookahead = 12;                  // cells of the route scanned for parked robots at decision points
  int park_penalty = 32;               // extra cost of crossing a parked robot's cell in detour searches
  int loop_penalty_scale = 64;         // ... times this for the way back of a parked robot's loop
  int max_reroutes = 16;               // detours + step-asides per robot
  bool loops_count_as_demand = false;  // robots looping back to their goal count in demand
  int max_holds = 0;                   // loops a robot drives instead of parking on a goal still in demand
  bool parking_order = true;           // deepest goal in a one-way aisle parks first (stay)
  int max_gate_loops = 24;             // loops a robot drives waiting for that order
  int unstick_wait = 2;                // steps two facing robots wait before one steps aside
  int stall_steps = 0;                 // watchdog: steps without any move (0: automatic)
  int livelock_steps = 0;              // watchdog: steps without a new finished robot (0: automatic)
};

struct ScheduleStats {
  std::int64_t steps = 0;
  std::int64_t moves = 0;              // cells entered, over all robots
  std::int64_t contention_events = 0;  // (robot, step) held while it had a next move
  std::int64_t yields = 0;             // parked robots that left their goal to make way
  std::int64_t holds = 0;              // loops driven instead of parking on a goal in demand
  std::int64_t gate_loops = 0;         // loops driven to let deeper goals in an aisle park first
  std::int64_t detours = 0;            // routes replaced to avoid parked robots
  std::int64_t step_asides = 0;        // robots that stepped aside for a facing robot
  std::int64_t waivers = 0;            // admissions that ignored capacity/headway/junction
};

struct ScheduleResult {
  PlanStatus status = PlanStatus::kSolved;
  std::string message;
  Solution solution;                 // executed paths (a valid prefix when not solved)
  std::vector<std::int64_t> finish;  // per robot: last arrival (stay) or vanish step; -1 if not
  ScheduleStats stats;
};

class EdgeScheduler {
 public:
  EdgeScheduler(const RoutingGraph& graph, SchedulerOptions options);

  // routes[i] runs from inst.starts[i] to inst.goals[i] along allowed moves. A route that does
  // not is replaced by a shortest one; a robot with none gives kNoRoute.
  ScheduleResult run(const Instance& inst, std::vector<std::vector<Cell>> routes,
                     const Termination& stop) const;

 private:
  const RoutingGraph* graph_;
  SchedulerOptions options_;
};

}  // namespace tracs
