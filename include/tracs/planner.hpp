// The TRACS planner end to end (paper sec. II): routing graph -> hybrid spatial routing ->
// (stay: goal-aware route refinement) -> edge-based traffic coordination, with the metrics of
// SPEC §2. One entry point, `solve`, with every setting in PlanOptions.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tracs/edge_scheduler.hpp"
#include "tracs/goal_avoidance.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/hybrid_router.hpp"
#include "tracs/instance.hpp"
#include "tracs/lacam.hpp"
#include "tracs/parking_pibt.hpp"
#include "tracs/plan_improvement.hpp"
#include "tracs/plan_polish.hpp"
#include "tracs/plan_reordering.hpp"
#include "tracs/plan_status.hpp"
#include "tracs/prioritized_planning.hpp"
#include "tracs/solution.hpp"
#include "tracs/staging.hpp"
#include "tracs/tail_shortening.hpp"
#include "tracs/unfinished_repair.hpp"

namespace tracs {

struct PlanOptions {
  Variant variant = Variant::kStay;
  double rho = 1.0;  // capacity ratio of C(e) = max(1, floor(rho * l(e)))
  int headway = 0;   // Delta, steps between entries to one edge
  // k, radius, threads of the hybrid router. The junction table is off by default: on maps
  // whose open areas are street grids (thousands of junctions) building it costs more than
  // the A* + cache it replaces (warehouse-10-20-10-2-1: 355-735 ms vs 120 ms for N=1000).
  RouterOptions router = [] {
    RouterOptions r;
    r.use_table = false;
    return r;
  }();
  // Wall clock for the whole of solve(): routing, scheduling, metrics and validation (<= 0:
  // none), counted from `clock_start` when given (the CLI passes its own start, so that
  // loading and graph construction count too), else from the call.
  double time_limit_s = 60;
  std::optional<std::chrono::steady_clock::time_point> clock_start;
  std::int64_t max_steps = 0;  // hard step limit (0: automatic, 64 x (width + height) + 1000)
  bool avoid_goals = true;     // stay: refine routes away from goals parked before they pass
  GoalAvoidOptions goal_avoid;
  SchedulerOptions scheduler;  // the rest of the scheduler's settings (variant/rho/headway
                               // are taken from above)
  // When the scheduler's watchdog ends a run unfinished (no_progress), LaCAM continues from
  // the configuration it reached (lacam.hpp), under the same deadline and step limit.
  bool finish_with_search = true;
  LacamOptions lacam;  // its variant is taken from above
  // stay, with finish_with_search: before that search, a run left at most repair.up_to robots
  // short has them planned again around the others (unfinished_repair.hpp); the search runs
  // only if that fails.
  RepairOptions repair;
  // stay: the finishing search of a scheduler attempt that is not the last may use this share
  // of the time left (1: all of it); the attempts after it get the rest. Stress seed 1390 (140
  // robots, 532 cells): the first attempt's search (6,911 configurations) took all of the 10 s
  // that prioritized planning needs 0.5 s of.
  double search_time_share = 0.5;
  // With the search behind it, the scheduler's livelock bound (steps without a new robot
  // finished) is this many steps instead of 8 x (width + height) + 512; 0 keeps that. Handing
  // over early keeps the scheduler's slow tail out of the plan (warehouse-10-20-10-2-1, N=500,
  // random-1..25: 24 solved either way, median flowtime/LB 2.46 with 256 against 2.85).
  int handover_steps = 256;
  // stay: when scheduler + search end unsolved, up to this many attempts in all (planner.cpp,
  // kAttemptOrder): staging through holding cells (staging.hpp), prioritized planning
  // (prioritized_planning.hpp), three more scheduler runs, each with one setting changed, then
  // safe parking from the start (parking_pibt.hpp) with the search behind it. In a dense fleet
  // staging comes first (StagingOptions::first_density). 1: no retry, at most 7.
  int attempts = 7;
  bool stage = true;  // the staging attempt (off: skipped)
  StagingOptions staging;
  bool prioritize = true;  // the prioritized-planning attempt (off: skipped)
  PrioritizedOptions prioritized;
  ParkingOptions parking;  // the last attempt's settings ...
  int parking_tries = 6;   // ... and its runs, seeds parking.seed, +1, ... until one solves
  // When every attempt ends unsolved and time is left: the search on the whole problem from
  // the starts, bounded by the deadline and its own memory bound (below) instead of
  // lacam.max_nodes. Small puzzle-like instances need far more configurations than a
  // finishing search keeps.
  bool last_search = true;
  // Its memory bound, in place of lacam.max_memory_mb (which the finishing searches keep). Of
  // the 50 stress seeds of 2,000 that 512 MB left unsolved, 1024 MB solves 149, 471 and 722
  // within the 10 s limit (722: 3.6 s, 1.36M configurations, just past 512 MB).
  std::size_t last_search_memory_mb = 1024;
  // After the search from the starts, when it does not solve either: the best attempt's finishing search, if
  // it gave up (on lacam.max_nodes or its share of the time), goes on from where it stopped with the time
  // left, bounded by lacam.max_memory_mb instead of the node count (roughened stress seed 4797, 36 robots on
  // a 63x7 map: 20,000 configurations leave one robot short, 50,000 solve it). Second, because where the
  // search from the starts solves, its plans are shorter.
  bool continue_search = true;
  // stay: replay the plan once more at the end, letting a robot that is ready pass a cell ahead
  // of one that has yet to come (plan_reordering.hpp); kept when the flowtime drops. Off by
  // default: on warehouse-10-20-10-2-1, N = 1000, random-1 it takes flowtime from 178,329 to
  // 174,776 (-2.0%) and planning from a median of 25.9 ms to 44.3 ms (session 20).
  bool reorder = false;
  ReorderOptions reordering;
  // stay: then improve the solved plan by large neighbourhood search (plan_improvement.hpp) for
  // improvement.time_s seconds and/or improvement.iterations neighbourhoods, and at most until
  // nine tenths of the time limit (the rest is for the metrics and the self-check); every plan
  // it keeps is valid. A staged plan is first replanned from its first half
  // (ImproveOptions::replan_first_half). Off by default: it is an anytime phase that trades
  // planning time for flowtime (warehouse-10-20-10-2-1, N = 1000, random-1: 2.22x the lower
  // bound after about 26 ms; then 1.59x after about 0.14 s of improvement, 1.5x after about
  // 0.56 s, 1.36x after 5 s; session 22).
  bool improve = false;
  ImproveOptions improvement;
  // stay, when `improve` is off: a solved plan above polish.above times the lower bound gets
  // polish.iterations neighbourhoods of that phase (plan_polish.hpp; improvement's neighbourhood
  // size, search bound and seed), then the tail shortening. On by default: the plans the
  // searches finish can be tens of times the bound (stress seeds 1-2,000: 143 of 1,014 solved
  // `stay` plans above 3x; with the polish 33, at a median of 12 ms more; session 27).
  PolishOptions polish;
  // stay: after the reordering and the improvement phase, the robots that finish last
  // replanned while that ends the plan earlier, when its end is uneven (tail_shortening.hpp;
  // tail.enabled, tail.ratio). On by default: on warehouse-20-40-10-2-1 at N = 1000 the
  // scheduler and its search leave a few robots finishing long after the rest (random-1:
  // makespan 1,109, then 433).
  TailOptions tail;
  bool validate = true;  // run the independent validator on the result (not timed)
  // The lower bound and path quality of the metrics: a grid search per robot. Off: lower_bound
  // -1 and distances_complete false (staging's halves, whose bounds nobody reads).
  bool distance_metrics = true;
};

// Path quality of one distance bucket (SPEC §2): executed moves / BFS distance.
struct QualityBucket {
  std::string name;
  std::size_t count = 0;
  double mean = 0, median = 0, p5 = 0, p95 = 0;
};

struct PlanMetrics {
  double success_rate = 0;       // robots finished / N
  std::int64_t makespan = 0;     // largest finish step (finished robots)
  std::int64_t flowtime = 0;     // sum of finish steps (sum of costs, stay semantics)
  double planning_ms = 0;        // routing + scheduling wall time, up to the complete plan (SPEC 2)
  double check_ms = 0;           // after it: these metrics and the self-validation of the plan
  double graph_ms = 0;           // routing-graph construction, reported beside it
  double routing_ms = 0;         // of planning_ms: hybrid routing (+ refinement) of the
                                 // direct routes, 0 when no scheduler run needed them
  double scheduling_ms = 0;      // of planning_ms: the attempts (scheduler, staging, ...); the
                                 // reordering pass is in planning_ms, its time in reorder.ms
  std::int64_t cell_visits = 0;  // cells entered, over all robots
  // (robot, step) pairs in which a robot that still has a move to make waits, read from the
  // final plan: SPEC 2's robots held while they had a next move, counted the same way whichever
  // stage made the plan (staging, a search, the improvement phase) and as `tracs bench` counts
  // any planner's plan. The scheduler's own count of its holds is scheduler.contention_events.
  std::int64_t contention_events = 0;
  std::int64_t lower_bound = 0;   // sum of BFS distances start -> goal
  std::int64_t route_length = 0;  // sum of planned route moves before scheduling (staged
                                  // first: the two halves' routes)
  std::array<QualityBucket, 4> path_quality;
  ScheduleStats scheduler;  // yields, detours, holds, ...
  GoalAvoidReport goal_avoid;
  RepairReport repair;            // the repair of a run left a few robots short, if it ran
  FinishReport finisher;          // the configuration search after the scheduler, if it ran
  StagingReport staging;          // staging through holding cells, when the attempts came to it
  PrioritizedReport prioritized;  // prioritized planning, when the attempts came to it
  ParkingReport parking;          // safe parking, when the attempts came to it
  FinishReport continued_search;  // the finishing search gone on after every attempt
  FinishReport last_search;       // the search from the starts after every attempt (from_step 0)
  ReorderReport reorder;          // the reordering pass at the end (PlanOptions::reorder)
  ImproveReport improve;          // the improvement phase after it (PlanOptions::improve)
  ImproveReport polish;           // the bounded polish (PlanOptions::polish), when it ran
  TailReport tail;                // the tail shortening (PlanOptions::tail)
  int attempts = 0;               // attempts made (stay retries with other settings)
  bool validated = false;         // the validator ran and found the plan valid
  // The deadline passed while the BFS distances were computed: lower_bound is -1 and the path
  // quality covers only the robots measured until then.
  bool distances_complete = true;
  double peak_rss_mb = 0;  // the process's peak resident set at the end (getrusage)
};

struct PlanResult {
  PlanStatus status = PlanStatus::kSolved;
  std::string message;  // why not solved (robots, cells, step), empty when solved
  Solution solution;
  std::vector<std::int64_t> finish;  // per robot, -1 when unfinished
  PlanMetrics metrics;
};

// Plans `inst` on a built graph (graph_ms taken from its report) or a bare RoutingGraph.
// Every phase polls the deadline: routing before each robot, goal refinement and scheduling
// before they start (the scheduler also before every step), the metrics every 64 robots, and
// validation before it starts; a passed deadline gives kTimeLimit and says in which phase.
PlanResult solve(const BuiltGraph& built, const Instance& inst, const PlanOptions& options);
PlanResult solve(const RoutingGraph& graph, const Instance& inst, const PlanOptions& options);

// {"success_rate":..,"makespan":..,..,"path_quality":{"0-20":{"count":..,"mean":..},..}}
nlohmann::json metrics_to_json(const PlanMetrics& m);
// The PlanOptions as recorded in outputs ("params").
nlohmann::json options_to_json(const PlanOptions& o);

}  // namespace tracs
