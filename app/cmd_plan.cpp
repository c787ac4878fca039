// `tracs plan`: route and schedule a fleet (paper sec. II) and write the plan. Exit 0 solved,
// 1 not solved within the limits, 2 bad input.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/input_error.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/planner.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/termination.hpp"

namespace tracs::cli {

namespace {

struct PlanArgs {
  std::string map;
  std::string scen;
  std::size_t n = 0;
  std::size_t random = 0;
  std::uint64_t seed = 1;
  std::string at_goal = "stay";
  std::string finisher = "search";
  std::string continue_search = "on";
  std::string last_search = "on";
  std::string staging = "on";
  std::string hold_in_place = "on";
  std::string prioritized = "on";
  std::string improve_replan = "on";
  std::string tail = "on";
  std::string tail_beyond_last = "on";
  PlanOptions options;
  std::string text_out;
  std::string json_out;
};

// The status line when the deadline passed before solve() could start.
int time_limit_before_planning(const PlanArgs& args, const char* phase,
                               std::chrono::steady_clock::time_point start) {
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("not solved (time_limit) at-goal={} planning_ms=0.0 elapsed_ms={:.1f}\n",
                           args.at_goal, ms);
  std::cerr << fmt::format(
      "time_limit: {} s passed during {} ({:.0f} ms after the start); no plan "
      "written\n",
      args.options.time_limit_s, phase, ms);
  return kExitFailed;
}

// The summary line's field for the improvement phase or the polish: flowtime before and after,
// the neighbourhoods kept, and the replanned plan's flowtime when it was kept.
std::string neighbourhood_field(const ImproveReport& r) {
  if (!r.used) return "unused";
  return fmt::format("{}->{}:{}_of_{}_kept{}", r.flowtime_before, r.flowtime_after, r.accepted, r.iterations,
                     r.replan.kept ? fmt::format(":replanned_{}", r.replan.flowtime) : std::string());
}

// The summary line's field for staging: its status, and the scheduler run compared with it.
std::string staging_field(const StagingReport& r) {
  if (!r.used) return "unused";
  std::string s(to_string(r.status));
  if (!r.compared) return s;
  if (r.compared_flowtime < 0) return s + ":scheduler_unsolved";
  return fmt::format("{}:scheduler_{}_{}", s, r.compared_flowtime, r.replaced ? "kept" : "not_kept");
}

int run_plan(PlanArgs& args) {
  // --time-limit covers the whole command up to the answer: loading, graph construction,
  // planning and validation. Writing the plan files afterwards is not cut short (an 85 MB
  // JSON plan of 20,000 robots takes about 0.7 s).
  const auto start = std::chrono::steady_clock::now();
  args.options.clock_start = start;
  const Termination deadline(args.options.time_limit_s, 0, start);
  const Grid grid = read_map(args.map);
  Instance inst;
  if (!args.scen.empty()) {
    if (args.n == 0) throw InputError(args.scen, 0, "-N/--agents is required with --scen");
    inst = make_instance(grid, read_scen(args.scen), args.n);
  } else if (args.random > 0) {
    try {
      inst = random_instance(grid, args.random, args.seed);
    } catch (const std::invalid_argument& e) {
      throw InputError(args.map, 0, e.what());
    }
  } else {
    std::cerr << "error: give --scen FILE -N n, or --random n\n";
    return kExitBadInput;
  }
  args.options.variant = *parse_variant(args.at_goal);
  args.options.finish_with_search = args.finisher == "search";
  args.options.continue_search = args.continue_search == "on";
  args.options.last_search = args.last_search == "on";
  args.options.stage = args.staging == "on";
  args.options.staging.hold_in_place = args.hold_in_place != "off";
  if (args.hold_in_place == "first") args.options.staging.first_beyond_lattice_from = 1;
  args.options.prioritize = args.prioritized == "on";
  args.options.improvement.replan_first_half = args.improve_replan == "on";
  args.options.tail.enabled = args.tail == "on";
  args.options.tail.beyond_last = args.tail_beyond_last == "on";
  if (deadline.time_up()) return time_limit_before_planning(args, "loading the inputs", start);
  const BuiltGraph built = build_routing_graph(grid, {}, &deadline);
  if (built.report.interrupted) {
    return time_limit_before_planning(args, "the routing-graph construction", start);
  }
  const PlanResult res = solve(built, inst, args.options);
  const PlanMetrics& m = res.metrics;
  const bool solved = res.status == PlanStatus::kSolved;
  std::cout << fmt::format(
      "{} ({}) at-goal={} robots={} success_rate={:.4f} makespan={} flowtime={} lower_bound={} "
      "planning_ms={:.1f} check_ms={:.1f} graph_ms={:.1f} peak_rss_mb={:.1f} repair={} search={} staging={} "
      "prioritized={} parking={} improve={} polish={} tail={}\n",
      solved ? "solved" : "not solved", to_string(res.status), args.at_goal, inst.size(), m.success_rate,
      m.makespan, m.flowtime, m.lower_bound, m.planning_ms, m.check_ms, m.graph_ms, m.peak_rss_mb,
      m.repair.used ? fmt::format("{}:{}_robots:{}_grouped", m.repair.solved ? "solved" : "failed",
                                  m.repair.unfinished, m.repair.grouped)
                    : std::string("unused"),
      m.finisher.used ? fmt::format("{}:from_step_{}:{}_robots{}", to_string(m.finisher.status),
                                    m.finisher.from_step, m.finisher.unfinished,
                                    m.continued_search.used
                                        ? fmt::format("+continued:{}", to_string(m.continued_search.status))
                                        : std::string())
                      : std::string("unused"),
      staging_field(m.staging),
      m.prioritized.used ? fmt::format("{}:{}_orders", to_string(m.prioritized.status), m.prioritized.orders)
                         : std::string("unused"),
      m.parking.used ? fmt::format("{}:{}_released", to_string(m.parking.status), m.parking.parked)
                     : std::string("unused"),
      neighbourhood_field(m.improve), neighbourhood_field(m.polish),
      m.tail.used ? fmt::format("{}->{}", m.tail.makespan_before, m.tail.makespan_after)
                  : std::string("unused"));
  if (!solved) std::cerr << res.message << '\n';
  SolutionMeta meta;
  meta.map_file = std::filesystem::path(args.map).filename().string();
  meta.solver = "tracs";
  meta.solved = solved;
  meta.comp_time_ms = m.planning_ms;
  meta.metrics = metrics_to_json(m);
  meta.params = options_to_json(args.options);
  meta.params["status"] = std::string(to_string(res.status));
  if (res.solution.paths.size() != inst.size()) {
    if (!args.text_out.empty() || !args.json_out.empty()) {
      std::cerr << "no plan written: the planner stopped (" << to_string(res.status)
                << ") before any robot was scheduled\n";
    }
  } else if (!args.text_out.empty()) {
    if (args.options.variant != Variant::kStay) {
      std::cerr << "warning: -o writes the text format of stay plans only; use --json for vanish\n";
    } else {
      write_file_atomic(args.text_out,
                        [&](std::ostream& out) { write_solution_text(out, grid, inst, res.solution, meta); });
    }
  }
  if (!args.json_out.empty() && res.solution.paths.size() == inst.size()) {
    write_file_atomic(args.json_out,
                      [&](std::ostream& out) { write_solution_json(out, grid, inst, res.solution, meta); });
  }
  return solved ? kExitOk : kExitFailed;
}

// The options that turn the improvement phase on.
struct ImproveFlags {
  CLI::Option* time;
  CLI::Option* iterations;
};

// What runs on a solved plan: the reordering, the improvement phase and the tail shortening.
ImproveFlags add_after_plan_options(CLI::App& cmd, PlanArgs& args) {
  cmd.add_flag("--reorder", args.options.reorder,
               "stay: replay the plan once more at the end, letting a robot that is ready pass a "
               "cell ahead of one that has yet to come; kept when the flowtime drops (about -5% "
               "on staged plans, for more planning time)");
  cmd.add_option("--reorder-budget", args.options.reordering.check_budget,
                 "nodes one acyclicity check of --reorder may visit before the switch is given up")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30))
      ->capture_default_str();
  cmd.add_option("--reorder-retry", args.options.reordering.retry_steps,
                 "steps after which a robot whose switch --reorder refused tries again")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  auto* time =
      cmd.add_option("--improve", args.options.improvement.time_s,
                     "then improve the plan (stay or vanish) by large neighbourhood search for SEC seconds "
                     "(anytime, within --time-limit; every kept plan is valid)")
          ->check(finite_number())
          ->check(CLI::Range(1e-6, 1e9));
  auto* iterations = cmd.add_option("--improve-iterations", args.options.improvement.iterations,
                                    "improve for at most this many neighbourhoods (alone: no time bound "
                                    "but --time-limit, and the same plan for a seed)")
                         ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40));
  cmd.add_option("--improve-neighborhood", args.options.improvement.neighborhood,
                 "robots replanned together in one step of --improve")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20))
      ->capture_default_str();
  cmd.add_option("--improve-max-expansions", args.options.improvement.max_expansions,
                 "states one robot's search in --improve may expand before it gives up")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--improve-replan-widen-after", args.options.improvement.replan_widen_after,
                 "expansions after which a robot's search in the replanning (--improve-replan, and the "
                 "polish's) accepts arriving one step later than the fastest, again after each as many "
                 "more (0: the fastest path)")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd.add_option("--improve-seed", args.options.improvement.seed, "seed of --improve's random choices")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd.add_option(
         "--improve-threads", args.options.improvement.threads,
         "searchers of --improve replanning at once, in rounds (the same plan for a seed and a count)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->capture_default_str();
  cmd.add_option(
         "--improve-replan", args.improve_replan,
         "stay: when the plan is staged, --improve first replans every robot from the staged plan's "
         "first half (starts -> holding cells), deepest goals first, and keeps that plan when shorter")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--polish-above", args.options.polish.above,
                 "stay, without --improve: a plan whose flowtime is above this times the lower bound gets "
                 "--polish-iterations neighbourhoods of --improve's search, on fleets of up to "
                 "--polish-iterations x --improve-neighborhood / 2 robots (0: never)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  cmd.add_option("--polish-replan-up-to", args.options.polish.replan_up_to,
                 "stay, without --improve: a staged plan of robots x free cells up to this is first "
                 "replanned from its first half, as --improve-replan does (0: never)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 62))
      ->capture_default_str();
  cmd.add_option("--polish-retry-neighborhood", args.options.polish.retry_neighborhood,
                 "stay, without --improve: a plan still above --polish-above after the polish gets "
                 "--polish-iterations neighbourhoods more of this many robots (0: never)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 20))
      ->capture_default_str();
  cmd.add_option("--polish-iterations", args.options.polish.iterations,
                 "neighbourhoods of the polish (--improve-neighborhood, --improve-max-expansions and "
                 "--improve-seed apply to it)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--tail", args.tail,
                 "stay: replan the robots that finish last while that ends the plan earlier, when the last "
                 "finishes more than --tail-ratio times later than the median robot")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--tail-beyond-last", args.tail_beyond_last,
                 "--tail: when the last robot cannot end earlier, go on with the other robots finishing far "
                 "late (none then ends after it)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--tail-ratio", args.options.tail.ratio,
                 "--tail runs when the makespan is more than this times the median finish step (0: always)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  cmd.add_option("--tail-searches", args.options.tail.max_searches, "searches --tail may run in all")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30))
      ->capture_default_str();
  cmd.add_option(
         "--tail-states", args.options.tail.max_expansions,
         "states one search of --tail may expand before it gives up (0: the larger of 20,000 and four "
         "per cell)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40))
      ->capture_default_str();
  return {time, iterations};
}

// The configuration searches: the finishing search, the attempts, the last searches.
void add_search_options(CLI::App& cmd, PlanArgs& args) {
  cmd.add_option("--finisher", args.finisher,
                 "what continues a run the scheduler's watchdog stopped: search (stay: the repair of a few "
                 "robots short first, then LaCAM) or none (the scheduler alone)")
      ->check(CLI::IsMember({"search", "none"}))
      ->capture_default_str();
  cmd.add_option("--handover-steps", args.options.handover_steps,
                 "with the search on: steps without a robot finishing before the scheduler stops "
                 "(0: its own bound, 8 x (width + height) + 512)")
      ->check(CLI::Range(0, 1'000'000'000))
      ->capture_default_str();
  cmd.add_option("--repair-up-to", args.options.repair.up_to,
                 "stay: a run the scheduler leaves at most this many robots short has them planned again "
                 "around the others, with the robots parked in their way, before the search (0: never)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--repair-density", args.options.repair.max_density,
                 "robots per free cell up to which that repair runs (denser: the search alone)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--repair-group", args.options.repair.group,
                 "robots parked in a short robot's way that the repair may plan again with it (0: none)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 20))
      ->capture_default_str();
  cmd.add_option("--attempts", args.options.attempts,
                 "stay: attempts before giving up, 1 to 7: the scheduler, staging through holding cells, "
                 "prioritized planning, three scheduler runs with one setting changed each, then safe "
                 "parking from the start")
      ->check(CLI::Range(1, 7))
      ->capture_default_str();
  cmd.add_option("--search-nodes", args.options.lacam.max_nodes,
                 "configurations the search may keep before it gives up")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--search-restart", args.options.lacam.restart,
                 "probability that the search, meeting a configuration it knew, goes on from the start "
                 "instead (0: never)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--last-search", args.last_search,
                 "when every attempt ends unsolved: the search from the starts with the time left, "
                 "bounded by memory instead of --search-nodes")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--last-search-mb", args.options.last_search_memory_mb,
                 "memory bound of that search, MB (the finishing searches keep about 512 MB)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20))
      ->capture_default_str();
  cmd.add_option("--continue-search", args.continue_search,
                 "when the search from the starts does not solve either: the best attempt's search goes "
                 "on from where it gave up, with the time left, bounded by memory instead of "
                 "--search-nodes")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
}

// stay: staging through holding cells and prioritized planning.
void add_staging_options(CLI::App& cmd, PlanArgs& args) {
  cmd.add_option(
         "--staging", args.staging,
         "stay: the attempt that plans starts -> holding cells in the open areas and goals -> holding "
         "cells on the reversed graph, then joins the two")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--prioritized", args.prioritized,
                 "stay: the attempt that plans one robot at a time around the ones before it, moving "
                 "a robot that finds no path to a random earlier place in the order")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--prioritized-states", args.options.prioritized.max_expansions,
                 "states that attempt's searches may expand in all before it gives up")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--staging-takeover", args.options.staging.search_unfinished,
                 "stay: robots the first scheduler run may leave for its finishing search; with more, "
                 "staging takes over at once when the holding cells fit every robot (0: the search "
                 "always runs)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--staging-first", args.options.staging.first_density,
                 "stay: robots per free cell from which staging runs before the scheduler, when the "
                 "holding cells fit every robot (0: never first)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--staging-first-crossings", args.options.staging.first_crossings,
                 "stay: staging also runs first, when the holding cells fit every robot, from this "
                 "many other robots' goals expected on a robot's way (robots per free cell times the "
                 "mean Manhattan distance from start to goal; 0: no such rule)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  cmd.add_option("--staging-first-crossings-from", args.options.staging.first_crossings_from,
                 "stay: the fleet size from which --staging-first-crossings applies")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40))
      ->capture_default_str();
  cmd.add_option("--staging-compare-below", args.options.staging.compare_below,
                 "stay: where staging went first by --staging-first and less than this share of the "
                 "free cells lies in one-cell corridors, the first scheduler run follows and the "
                 "plan of lower flowtime after the passes is kept (with --improve: the shorter goes to "
                 "it, with the staged first half; 0: never)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--hold-in-place", args.hold_in_place,
                 "stay: when the holding cells are too few, robots hold their own goal, a spare cell "
                 "or their start in staging where blocking it cuts no way the plan needs (then staging "
                 "goes first in a dense fleet only from 2,000 robots); first: at any size")
      ->check(CLI::IsMember({"on", "off", "first"}))
      ->capture_default_str();
  cmd.add_option("--staging-wide-period", args.options.staging.wide_period,
                 "stay: when the holding cells are too few, a street column in every this many "
                 "instead of every 3 is tried too (0: not)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
}

}  // namespace

void add_plan_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan collision-free routes for a fleet (TRACS)");
  cmd->add_option("--map", args->map, "MovingAI .map file")->required();
  auto* scen = cmd->add_option("--scen", args->scen, "MovingAI .scen file (first N rows)");
  cmd->add_option("-N,--agents", args->n, "number of robots taken from the scen")
      ->check(unsigned_integer())
      ->check(CLI::PositiveNumber);
  auto* rnd = cmd->add_option("--random", args->random, "n robots with random distinct starts/goals")
                  ->check(unsigned_integer())
                  ->check(CLI::PositiveNumber);
  scen->excludes(rnd);
  cmd->add_option("--seed", args->seed, "seed of --random")->check(unsigned_integer())->capture_default_str();
  cmd->add_option("--at-goal", args->at_goal, "stay (occupy the goal) or vanish (leave the floor)")
      ->check(CLI::IsMember({"stay", "vanish"}))
      ->capture_default_str();
  cmd->add_option("--rho", args->options.rho, "edge capacity ratio in (0,1]: C(e)=max(1,floor(rho*l(e)))")
      ->check(finite_number())
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  cmd->add_option("--headway", args->options.headway, "steps between two entries to one edge")
      ->check(CLI::Range(0, 1'000'000))
      ->capture_default_str();
  cmd->add_option("-k", args->options.router.k, "entry/exit candidates per robot")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--threads", args->options.router.threads, "routing threads")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--time-limit", args->options.time_limit_s,
                  "wall-clock seconds from the start: loading, graph, planning, validation")
      ->check(finite_number())
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_search_options(*cmd, *args);
  add_staging_options(*cmd, *args);
  const ImproveFlags improve = add_after_plan_options(*cmd, *args);
  cmd->add_option("-o,--output", args->text_out, "write the plan (lacam3 text format, stay only)");
  cmd->add_option("--json", args->json_out, "write the plan as JSON (paths, metrics, parameters)");
  cmd->callback([args, &run, improve] {
    args->options.improve = improve.time->count() > 0 || improve.iterations->count() > 0;
    if (improve.time->count() == 0) args->options.improvement.time_s = 0;  // iterations alone
    run = [args] { return run_plan(*args); };
  });
}

}  // namespace tracs::cli
