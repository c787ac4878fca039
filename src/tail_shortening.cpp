// Tail shortening (tail_shortening.hpp).
#include "tracs/tail_shortening.hpp"

#include <algorithm>
#include <chrono>

#include "lns.hpp"
#include "planner_parts.hpp"

namespace tracs {
namespace {

using improve_detail::Lns;

// The distance tables of the robots replanned (up to a neighbourhood's per round); past the
// bound each search fills one scratch table again.
constexpr std::size_t kDistanceBytes = std::size_t{64} << 20;

// True when the last robot finishes more than `ratio` times later than the median robot.
bool uneven_end(const Instance& inst, const std::vector<std::vector<Cell>>& paths, double ratio,
                TailReport& report) {
  std::vector<std::int64_t> finish;
  plan_detail::read_finish(inst, Variant::kStay, paths, finish);
  for (const std::int64_t f : finish) report.flowtime_before += f;
  report.makespan_before = *std::max_element(finish.begin(), finish.end());
  const auto mid = finish.begin() + static_cast<std::ptrdiff_t>(finish.size() / 2);
  std::nth_element(finish.begin(), mid, finish.end());
  report.finish_median = *mid;
  return ratio <= 0 || static_cast<double>(report.makespan_before) > ratio * static_cast<double>(*mid);
}

std::int32_t last_robot(const Lns& lns, std::size_t n) {
  std::int32_t last = 0;
  for (std::int32_t r = 1; r < static_cast<std::int32_t>(n); ++r) {
    if (lns.finish(r) > lns.finish(last)) last = r;
  }
  return last;
}

// Robot r finishes far late: more than 1.5 times after step `late_after`.
bool far_late(const Lns& lns, std::int32_t r, std::int64_t late_after) {
  return 2 * static_cast<std::int64_t>(lns.finish(r)) > 3 * late_after;
}

// The latest far-late robot not marked in `stuck`, -1 when there is none.
std::int32_t far_late_robot(const Lns& lns, const std::vector<std::uint8_t>& stuck, std::int64_t late_after) {
  std::int32_t far = -1;
  for (std::int32_t x = 0; x < static_cast<std::int32_t>(stuck.size()); ++x) {
    if (stuck[static_cast<std::size_t>(x)] || !far_late(lns, x, late_after)) continue;
    if (far < 0 || lns.finish(x) > lns.finish(far)) far = x;
  }
  return far;
}

// The robots that finish after step `after`, latest first, at most `cap` of them.
std::vector<std::int32_t> late_group(const Lns& lns, std::size_t n, std::int64_t after, std::size_t cap) {
  std::vector<std::int32_t> late;
  for (std::int32_t x = 0; x < static_cast<std::int32_t>(n); ++x) {
    if (lns.finish(x) > after) late.push_back(x);
  }
  std::stable_sort(late.begin(), late.end(),
                   [&](std::int32_t a, std::int32_t b) { return lns.finish(a) > lns.finish(b); });
  if (late.size() > cap) late.resize(cap);
  return late;
}

// One search of the pass: the group replanned (r first unless `shuffle`), kept when the sum
// drops, even if r does not end earlier (then it is tried again); true when r ends earlier.
bool group_moves_earlier(Lns& lns, std::int32_t r, std::vector<std::int32_t>& group, bool shuffle,
                         TailReport& report) {
  ++report.searches;
  const std::int32_t before = lns.finish(r);
  return lns.replan(group, nullptr, false, shuffle) > 0 && lns.finish(r) < before;
}

// Late robots that hold each other up (goals on each other's ways, in a pocket that parked
// robots close) are rarely all around one of them: replanned together, latest first, eight and
// then sixteen of them (warehouse-20-40-10-2-1, N = 1000: random-24's makespan 912 -> 435,
// random-25's 789 -> 409; sixteen alone left random-25, more than that both). Only for a tail
// well past the late robots' step (those finishing after `late_after`): where the last robot
// ends just past it, the group seldom moves it and costs more than the neighbourhoods
// (warehouse-20-40 at N = 500: about 4 ms a plan for under 1% of flowtime and no step of
// makespan).
bool late_robots_move_earlier(Lns& lns, std::int32_t r, std::size_t n, std::int64_t late_after,
                              const TailOptions& options, TailReport& report) {
  if (!options.late_group || !far_late(lns, r, late_after)) return false;
  const std::size_t size = std::max<std::size_t>(options.neighborhood, 1);
  for (const std::size_t cap : {size, 2 * size}) {  // the smaller group fits more often
    if (report.searches >= options.max_searches) return false;
    std::vector<std::int32_t> group = late_group(lns, n, late_after, cap);
    if (group.size() < 2) continue;  // r alone was tried first
    if (group_moves_earlier(lns, r, group, false, report)) {
      ++report.late_kept;
      return true;
    }
    if (group.size() < cap) return false;  // the larger group would be the same
  }
  return false;
}

// Robot r moved earlier alone, with the robots around it, or with the other late robots;
// false when no try did.
bool move_earlier(Lns& lns, std::int32_t r, std::size_t n, std::int64_t late_after,
                  const TailOptions& options, TailReport& report) {
  std::vector<std::int32_t> group{r};
  ++report.searches;
  if (lns.replan(group, nullptr, true) > 0) return true;
  for (std::size_t k = 0; k < options.group_tries && report.searches < options.max_searches; ++k) {
    // The second half of the tries take twice as many robots.
    const std::size_t size = options.neighborhood * (2 * k < options.group_tries ? 1 : 2);
    group = lns.group_around(r, std::max<std::size_t>(size, 1));
    // First with r planned first, the others around it; then in random orders.
    if (group_moves_earlier(lns, r, group, k > 0, report)) return true;
  }
  return late_robots_move_earlier(lns, r, n, late_after, options, report);
}

}  // namespace

TailReport shorten_tail(const RoutingGraph& graph, const Instance& inst,
                        std::vector<std::vector<Cell>>& paths, const TailOptions& options,
                        const Termination* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  TailReport report;
  const auto done = [&] {
    report.ms = plan_detail::ms_since(t0);
    return report;
  };
  if (!options.enabled || paths.empty() || paths.size() != inst.size()) return done();
  const bool uneven = uneven_end(inst, paths, options.ratio, report);
  report.makespan_after = report.makespan_before;
  report.flowtime_after = report.flowtime_before;
  if (!uneven) return done();
  report.used = true;
  const MoveTable moves(graph);
  ImproveOptions lns_options;  // Lns keeps a reference: it lives as long as the searcher
  lns_options.max_expansions =
      options.max_expansions > 0
          ? options.max_expansions
          : improve_detail::default_max_expansions(static_cast<std::size_t>(moves.size()));
  const std::int32_t horizon = improve_detail::search_horizon(stop);
  Lns lns(graph.grid(), moves, inst, lns_options, horizon, options.seed, kDistanceBytes);
  if (!lns.load(paths, inst, stop)) {
    report.cut_short = stop != nullptr && stop->time_up();
    return done();
  }
  // Late: past the trigger's step (past the median when the pass runs always).
  const auto late_after =
      static_cast<std::int64_t>(std::max(options.ratio, 1.0) * static_cast<double>(report.finish_median));
  std::vector<std::uint8_t> stuck(inst.size(), 0);
  while (report.searches < options.max_searches) {
    if (stop != nullptr && stop->time_up()) {
      report.cut_short = true;
      break;
    }
    const std::int32_t last = last_robot(lns, inst.size());
    std::int32_t r = last;
    if (stuck[static_cast<std::size_t>(r)]) {
      r = options.beyond_last ? far_late_robot(lns, stuck, late_after) : -1;
      if (r < 0) break;
    }
    // Beyond the last robot, no path may end after it: the makespan never grows.
    lns.set_horizon(r == last ? horizon : std::min(horizon, lns.finish(last)));
    if (move_earlier(lns, r, inst.size(), late_after, options, report)) {
      ++report.shortened;
      // The way may be free now for those tried before (without beyond_last one stuck robot ends
      // the pass, as it did before session 29).
      if (options.beyond_last) std::fill(stuck.begin(), stuck.end(), 0);
    } else {
      stuck[static_cast<std::size_t>(r)] = 1;
    }
  }
  if (lns.flowtime() != report.flowtime_before) paths = lns.paths();
  report.flowtime_after = lns.flowtime();
  report.makespan_after = lns.finish(last_robot(lns, inst.size()));
  return done();
}

}  // namespace tracs
