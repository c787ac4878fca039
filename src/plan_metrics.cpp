// SPEC §2 metrics of a plan, and their JSON form.
#include <algorithm>

#include "tracs/grid_search.hpp"
#include "tracs/path_quality.hpp"
#include "tracs/planner.hpp"

namespace tracs {

void fill_metrics(const Grid& grid, const Instance& inst, PlanResult& res, const Termination& stop,
                  bool with_distances) {
  PlanMetrics& m = res.metrics;
  const std::size_t n = inst.size();
  std::size_t done = 0;
  std::array<std::vector<double>, kPathQualityBuckets.size()> ratios;
  GridDistance distance(grid);
  bool distances = with_distances;  // false once the deadline has passed: no more searches
  if (!distances) {
    m.distances_complete = false;
    m.lower_bound = -1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (distances && (i % 64) == 0 && stop.time_up()) {
      distances = false;
      m.distances_complete = false;
      m.lower_bound = -1;
    }
    const std::int32_t d = distances ? distance(inst.starts[i], inst.goals[i]) : kUnreachable;
    if (d > 0) m.lower_bound += d;
    const bool finished = i < res.finish.size() && res.finish[i] >= 0;
    if (i >= res.solution.paths.size()) continue;
    const auto& p = res.solution.paths[i];
    std::int64_t moves = 0;
    std::size_t last_move = 0;  // the step of the robot's last move
    for (std::size_t t = 1; t < p.size(); ++t) {
      if (p[t] == p[t - 1]) continue;
      ++moves;
      last_move = t;
    }
    m.cell_visits += moves;
    // Its waits before that move (the path has one cell per step).
    m.contention_events += static_cast<std::int64_t>(last_move) - moves;
    if (!finished) continue;
    ++done;
    m.flowtime += res.finish[i];
    m.makespan = std::max(m.makespan, res.finish[i]);
    const int b = bucket_of(d);
    if (b >= 0 && d > 0) ratios[b].push_back(static_cast<double>(moves) / d);
  }
  m.success_rate = n == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(n);
  for (std::size_t b = 0; b < ratios.size(); ++b) {
    auto& v = ratios[b];
    std::sort(v.begin(), v.end());
    QualityBucket& q = m.path_quality[b];
    q.name = kPathQualityBuckets[b].name;
    q.count = v.size();
    if (v.empty()) continue;
    double sum = 0;
    for (double x : v) sum += x;
    q.mean = sum / static_cast<double>(v.size());
    q.median = percentile(v, 0.50);
    q.p5 = percentile(v, 0.05);
    q.p95 = percentile(v, 0.95);
  }
}

namespace {

nlohmann::json tail_json(const TailReport& t) {
  return {{"used", t.used},
          {"searches", t.searches},
          {"shortened", t.shortened},
          {"late_kept", t.late_kept},
          {"makespan_before", t.makespan_before},
          {"makespan_after", t.makespan_after},
          {"finish_median", t.finish_median},
          {"flowtime_before", t.flowtime_before},
          {"flowtime_after", t.flowtime_after},
          {"cut_short", t.cut_short},
          {"ms", t.ms}};
}

nlohmann::json improve_json(const ImproveReport& im) {
  return {{"used", im.used},
          {"iterations", im.iterations},
          {"accepted", im.accepted},
          {"accepted_delayed", im.accepted_by[0]},
          {"accepted_area", im.accepted_by[1]},
          {"accepted_random", im.accepted_by[2]},
          {"accepted_small_cap", im.accepted_small_cap},
          {"flowtime_before", im.flowtime_before},
          {"flowtime_after", im.flowtime_after},
          {"cut_short", im.cut_short},
          {"replan",
           {{"used", im.replan.used},
            {"kept", im.replan.kept},
            {"cut_short", im.replan.cut_short},
            {"direct", im.replan.direct},
            {"via_holding", im.replan.via_holding},
            {"staged", im.replan.staged},
            {"rounds", im.replan.rounds},
            {"flowtime", im.replan.flowtime},
            {"ms", im.replan.ms}}},
          {"ms", im.ms},
          {"trace", im.trace}};
}

nlohmann::json staging_json(const StagingReport& st) {
  return {{"used", st.used},
          {"status", std::string(to_string(st.status))},
          {"holding_cells", st.holding_cells},
          {"held_goals", st.held_goals},
          {"held_starts", st.held_starts},
          {"forward_steps", st.forward_steps},
          {"backward_steps", st.backward_steps},
          {"route_length", st.route_length},
          {"compressed", st.compressed},
          {"took_over_from", st.took_over_from},
          {"goals_on_the_way", st.goals_on_the_way},
          {"compared", st.compared},
          {"compared_flowtime", st.compared_flowtime},
          {"replaced", st.replaced},
          {"ms", st.ms}};
}

// A configuration search's report (the finishing search, its continuation, the search from
// the starts).
nlohmann::json finish_json(const FinishReport& f) {
  return {{"used", f.used},
          {"status", std::string(to_string(f.status))},
          {"from_step", f.from_step},
          {"steps", f.steps},
          {"unfinished", f.unfinished},
          {"stages", f.stages},
          {"nodes", f.stats.nodes},
          {"revisits", f.stats.revisits},
          {"ms", f.ms}};
}

}  // namespace

nlohmann::json metrics_to_json(const PlanMetrics& m) {
  nlohmann::json j;
  j["success_rate"] = m.success_rate;
  j["makespan"] = m.makespan;
  j["flowtime"] = m.flowtime;
  j["planning_ms"] = m.planning_ms;
  j["check_ms"] = m.check_ms;
  j["graph_ms"] = m.graph_ms;
  j["routing_ms"] = m.routing_ms;
  j["scheduling_ms"] = m.scheduling_ms;
  j["cell_visits"] = m.cell_visits;
  j["contention_events"] = m.contention_events;
  j["lower_bound"] = m.lower_bound;
  j["distances_complete"] = m.distances_complete;
  j["peak_rss_mb"] = m.peak_rss_mb;
  j["flowtime_over_lower_bound"] =
      m.lower_bound > 0 ? static_cast<double>(m.flowtime) / static_cast<double>(m.lower_bound) : 0.0;
  j["route_length"] = m.route_length;
  nlohmann::json pq = nlohmann::json::object();
  for (const QualityBucket& q : m.path_quality) {
    pq[q.name] = {{"count", q.count}, {"mean", q.mean}, {"median", q.median}, {"p5", q.p5}, {"p95", q.p95}};
  }
  j["path_quality"] = pq;
  j["attempts"] = m.attempts;
  const RepairReport& rp = m.repair;
  j["repair"] = {{"used", rp.used},     {"solved", rp.solved},   {"unfinished", rp.unfinished},
                 {"direct", rp.direct}, {"grouped", rp.grouped}, {"moved", rp.moved},
                 {"ms", rp.ms}};
  j["finisher"] = finish_json(m.finisher);
  j["finisher"]["attempt"] = m.finisher.attempt;
  j["continued_search"] = finish_json(m.continued_search);
  j["last_search"] = finish_json(m.last_search);
  const ReorderReport& ro = m.reorder;
  j["reorder"] = {{"used", ro.used},
                  {"improved", ro.improved},
                  {"switches", ro.switches},
                  {"checks", ro.checks},
                  {"flowtime_before", ro.flowtime_before},
                  {"flowtime_after", ro.flowtime_after},
                  {"cut_short", ro.cut_short},
                  {"ms", ro.ms}};
  j["improve"] = improve_json(m.improve);
  j["polish"] = improve_json(m.polish);
  j["tail"] = tail_json(m.tail);
  j["staging"] = staging_json(m.staging);
  const PrioritizedReport& pr = m.prioritized;
  j["prioritized"] = {{"used", pr.used},
                      {"status", std::string(to_string(pr.status))},
                      {"orders", pr.orders},
                      {"most_planned", pr.most_planned},
                      {"expanded", pr.expanded},
                      {"last_failed", pr.last_failed},
                      {"ms", pr.ms}};
  const ParkingReport& p = m.parking;
  j["parking"] = {{"used", p.used},
                  {"tries", p.tries},
                  {"status", std::string(to_string(p.status))},
                  {"steps", p.steps},
                  {"parked", p.parked},
                  {"at_goal", p.at_goal},
                  {"group_parks", p.group_parks},
                  {"release_tests", p.release_tests},
                  {"ms", p.ms}};
  j["scheduler"] = {{"steps", m.scheduler.steps},     {"yields", m.scheduler.yields},
                    {"holds", m.scheduler.holds},     {"contention_events", m.scheduler.contention_events},
                    {"detours", m.scheduler.detours}, {"step_asides", m.scheduler.step_asides},
                    {"waivers", m.scheduler.waivers}};
  j["goal_avoidance"] = {{"late_crossings_before", m.goal_avoid.late_crossings_before},
                         {"late_crossings_after", m.goal_avoid.late_crossings_after},
                         {"rerouted", m.goal_avoid.rerouted}};
  j["validated"] = m.validated;
  return j;
}

nlohmann::json options_to_json(const PlanOptions& o) {
  return {{"at_goal", std::string(to_string(o.variant))},
          {"rho", o.rho},
          {"headway", o.headway},
          {"k", o.router.k},
          {"radius", o.router.radius},
          {"threads", o.router.threads},
          {"time_limit_s", o.time_limit_s},
          {"max_steps", o.max_steps},
          {"avoid_goals", o.avoid_goals},
          {"waiver_wait", o.scheduler.waiver_wait},
          {"finish_with_search", o.finish_with_search},
          {"handover_steps", o.handover_steps},
          {"repair_up_to", o.repair.up_to},
          {"repair_group", o.repair.group},
          {"repair_density", o.repair.max_density},
          {"attempts", o.attempts},
          {"search_nodes", o.lacam.max_nodes},
          {"search_time_share", o.search_time_share},
          {"continue_search", o.continue_search},
          {"last_search", o.last_search},
          {"last_search_memory_mb", o.last_search_memory_mb},
          {"staging", o.stage},
          {"staging_period", o.staging.period},
          {"staging_search_unfinished", o.staging.search_unfinished},
          {"staging_first_density", o.staging.first_density},
          {"staging_first_crossings", o.staging.first_crossings},
          {"staging_first_crossings_from", o.staging.first_crossings_from},
          {"staging_compare_below", o.staging.compare_below},
          {"staging_hold_in_place", o.staging.hold_in_place},
          {"staging_wide_period", o.staging.wide_period},
          {"staging_first_beyond_lattice_from", o.staging.first_beyond_lattice_from},
          {"prioritized", o.prioritize},
          {"prioritized_max_expansions", o.prioritized.max_expansions},
          {"prioritized_per_robot_cell", o.prioritized.per_robot_cell},
          {"prioritized_seed", o.prioritized.seed},
          {"reorder", o.reorder},
          {"reorder_check_budget", o.reordering.check_budget},
          {"reorder_retry_steps", o.reordering.retry_steps},
          {"improve", o.improve},
          {"improve_s", o.improvement.time_s},
          {"improve_iterations", o.improvement.iterations},
          {"improve_neighborhood", o.improvement.neighborhood},
          {"improve_max_expansions", o.improvement.max_expansions},
          {"improve_replan_widen_after", o.improvement.replan_widen_after},
          {"improve_seed", o.improvement.seed},
          {"improve_threads", o.improvement.threads},
          {"improve_replan", o.improvement.replan_first_half},
          {"polish_above", o.polish.above},
          {"polish_iterations", o.polish.iterations},
          {"polish_replan_up_to", o.polish.replan_up_to},
          {"polish_retry_neighborhood", o.polish.retry_neighborhood},
          {"tail", o.tail.enabled},
          {"tail_ratio", o.tail.ratio},
          {"tail_max_searches", o.tail.max_searches},
          {"tail_group_tries", o.tail.group_tries},
          {"tail_neighborhood", o.tail.neighborhood},
          {"tail_late_group", o.tail.late_group},
          {"tail_max_expansions", o.tail.max_expansions},
          {"tail_beyond_last", o.tail.beyond_last},
          {"tail_seed", o.tail.seed},
          {"search_seed", o.lacam.seed},
          {"search_goal_penalty", o.lacam.goal_penalty},
          {"search_restart", o.lacam.restart},
          {"parking_stall_steps", o.parking.stall_steps},
          {"parking_claim_radius", o.parking.claim_radius},
          {"parking_max_shadow", o.parking.max_shadow == ParkingOptions::kAnyShadow
                                     ? nlohmann::json(nullptr)
                                     : nlohmann::json(o.parking.max_shadow)},
          {"parking_tries", o.parking_tries}};
}

}  // namespace tracs
