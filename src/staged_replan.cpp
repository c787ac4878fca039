// Replanning a staged plan from its first half (staged_replan.hpp).
#include "staged_replan.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <optional>

#include "move_distances.hpp"
#include "occupancy_table.hpp"
#include "space_time_search.hpp"

namespace tracs::improve_detail {
namespace {

// dense_path() of each; nothing when one is not a path on the graph's cells.
std::optional<std::vector<DensePath>> dense(const Grid& grid, const MoveTable& moves,
                                            const std::vector<std::vector<Cell>>& paths) {
  std::vector<DensePath> out;
  out.reserve(paths.size());
  for (const auto& p : paths) {
    std::optional<DensePath> d = dense_path(grid, moves, p);
    if (!d) return std::nullopt;
    out.push_back(std::move(*d));
  }
  return out;
}

std::int64_t flowtime(const std::vector<DensePath>& paths) {
  std::int64_t s = 0;
  for (const DensePath& p : paths) s += static_cast<std::int64_t>(p.size()) - 1;
  return s;
}

class Replanner {
 public:
  Replanner(const RoutingGraph& graph, const MoveTable& moves, const Instance& inst,
            std::vector<DensePath> first, std::vector<DensePath> staged, GoalDistances& dist,
            const ReplanLimits& limits, ReplanReport& report)
      : graph_(graph),
        moves_(moves),
        limits_(limits),
        report_(report),
        occ_(moves.size()),
        search_(moves),
        dist_(dist),
        starts_(moves.ids(inst.starts)),
        goals_(moves.ids(inst.goals)),
        first_(std::move(first)),
        staged_(std::move(staged)),
        paths_(first_),
        way_(paths_.size(), Way::kFirstHalf) {
    occ_.assign(paths_);
  }

  // The robots, deepest goal first (ties in robot order).
  std::vector<std::int32_t> order() const;
  // Every robot once, in `order`; false when the time ran out. Robots that found no way end
  // in `stuck_` (still on their first half).
  bool first_pass(const std::vector<std::int32_t>& order);
  // The stuck robots take their staged paths, and the robots in the way are replanned; false
  // when the rounds or the time ran out with robots still stuck.
  bool settle(const std::vector<std::int32_t>& order);
  const std::vector<DensePath>& paths() const { return paths_; }
  // The report's tally of how the robots' paths came about.
  void count(ReplanReport& report) const {
    report.direct = static_cast<std::size_t>(std::count(way_.begin(), way_.end(), Way::kDirect));
    report.via_holding = static_cast<std::size_t>(std::count(way_.begin(), way_.end(), Way::kViaHolding));
    report.staged = static_cast<std::size_t>(std::count(way_.begin(), way_.end(), Way::kStaged));
  }

 private:
  bool replan(std::int32_t r, DensePath& path);
  bool direct(std::int32_t r, DensePath& out);
  bool via_first_half(std::int32_t r, DensePath& out);
  SearchLimits search_limits() const {
    return {limits_.horizon, limits_.max_expansions, limits_.widen_after};
  }
  bool out_of_time() const { return limits_.time_up && limits_.time_up(); }

  const RoutingGraph& graph_;
  const MoveTable& moves_;
  const ReplanLimits& limits_;
  ReplanReport& report_;
  OccupancyTable occ_;
  SpaceTimeSearch search_;
  GoalDistances& dist_;  // kept for the neighbourhood search after this one
  std::vector<std::int32_t> starts_, goals_;
  std::vector<DensePath> first_, staged_, paths_;
  std::vector<std::int32_t> stuck_;
  enum class Way : std::uint8_t { kFirstHalf, kDirect, kViaHolding, kStaged };
  std::vector<Way> way_;  // how each robot's path came about
};

std::vector<std::int32_t> Replanner::order() const {
  // Moves from the nearest cell where a first half ends (other than the robot's goal); a goal
  // none of them reaches counts as deepest.
  std::vector<Cell> ends;
  for (std::size_t i = 0; i < first_.size(); ++i) {
    if (first_[i].back() != goals_[i]) ends.push_back(moves_.cell(first_[i].back()));
  }
  const std::vector<std::int32_t> dist = moves_from_nearest(graph_, ends);
  std::vector<std::int32_t> depth(first_.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const std::int32_t d = dist[moves_.cell(goals_[i])];
    depth[i] = d < 0 ? std::numeric_limits<std::int32_t>::max() : d;
  }
  std::vector<std::int32_t> out(first_.size());
  std::iota(out.begin(), out.end(), 0);
  std::stable_sort(out.begin(), out.end(),
                   [&](std::int32_t a, std::int32_t b) { return depth[a] > depth[b]; });
  return out;
}

bool Replanner::direct(std::int32_t r, DensePath& out) {
  const auto i = static_cast<std::size_t>(r);
  return search_.plan(occ_, dist_.lazy(i), starts_[i], goals_[i], search_limits(), out);
}

// The first half to its end, then on from there once the search finds a way.
bool Replanner::via_first_half(std::int32_t r, DensePath& out) {
  const auto i = static_cast<std::size_t>(r);
  const DensePath& f = first_[i];
  const auto at = static_cast<std::int32_t>(f.size()) - 1;
  if (!search_.plan(occ_, dist_.lazy(i), f.back(), goals_[i], search_limits(), out, at)) return false;
  std::copy(f.begin(), f.end(), out.begin());
  return occ_.fits(out);  // the first half was in everyone's way until now: it fits, checked
}

// Robot r (on its first half) replanned, directly or by way of its first half; false when it
// found neither and stays on its first half.
bool Replanner::replan(std::int32_t r, DensePath& path) {
  const auto i = static_cast<std::size_t>(r);
  occ_.remove(r, paths_[i]);
  if (direct(r, path)) {
    way_[i] = Way::kDirect;
  } else if (via_first_half(r, path)) {
    way_[i] = Way::kViaHolding;
  } else {
    occ_.add(r, paths_[i]);  // its first half holds its place
    return false;
  }
  paths_[i] = path;
  occ_.add(r, paths_[i]);
  return true;
}

bool Replanner::first_pass(const std::vector<std::int32_t>& order) {
  const auto t0 = std::chrono::steady_clock::now();
  DensePath path;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (out_of_time()) return false;
    // At this pace, would it finish in time? Asked every 64 robots, and after every robot once a
    // twentieth of the time is gone (a few searches can take that long on the largest maps).
    if (limits_.max_ms > 0 && k > 0) {
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const bool ask = k % 64 == 0 || ms > 0.05 * limits_.max_ms;
      if (ask && ms * static_cast<double>(order.size()) / static_cast<double>(k) > limits_.max_ms)
        return false;
    }
    if (!replan(order[k], path)) stuck_.push_back(order[k]);
  }
  // Once more for the robots left, now that every other robot has its new path: about a third
  // of them find one (warehouse-10-20-10-2-1, N = 1000, random-1..5).
  std::erase_if(stuck_, [&](std::int32_t r) { return !out_of_time() && replan(r, path); });
  return !out_of_time();
}

bool Replanner::settle(const std::vector<std::int32_t>& order) {
  std::vector<std::uint8_t> in_table(paths_.size(), 1);
  DensePath path;
  while (!stuck_.empty()) {
    if (report_.rounds == static_cast<std::size_t>(limits_.rounds) || out_of_time()) return false;
    ++report_.rounds;
    // The stuck robots on their staged paths (valid among all the staged robots), and the
    // others that stand in the way of one of them out of the table.
    OccupancyTable these(moves_.size());
    for (const std::int32_t x : stuck_) {
      const auto i = static_cast<std::size_t>(x);
      if (in_table[i]) occ_.remove(x, paths_[i]);
      paths_[i] = staged_[i];
      way_[i] = Way::kStaged;
      these.add(x, paths_[i]);
    }
    std::vector<std::int32_t> in_way;
    for (const std::int32_t r : order) {
      const auto i = static_cast<std::size_t>(r);
      if (way_[i] == Way::kStaged || these.fits(paths_[i])) continue;
      occ_.remove(r, paths_[i]);
      in_table[i] = 0;
      in_way.push_back(r);
    }
    for (const std::int32_t x : stuck_) {
      occ_.add(x, paths_[static_cast<std::size_t>(x)]);
      in_table[static_cast<std::size_t>(x)] = 1;
    }
    stuck_.clear();
    for (const std::int32_t r : in_way) {
      if (out_of_time()) return false;
      if (!direct(r, path)) {
        stuck_.push_back(r);  // out of the table until it takes its staged path
        continue;
      }
      way_[static_cast<std::size_t>(r)] = Way::kDirect;
      paths_[static_cast<std::size_t>(r)] = path;
      occ_.add(r, path);
      in_table[static_cast<std::size_t>(r)] = 1;
    }
  }
  return true;
}

}  // namespace

std::optional<std::int64_t> replan_from_first_half(const RoutingGraph& graph, const MoveTable& moves,
                                                   const Instance& inst,
                                                   const std::vector<std::vector<Cell>>& first_half,
                                                   std::vector<std::vector<Cell>>& paths, GoalDistances& dist,
                                                   const ReplanLimits& limits, ReplanReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  report = ReplanReport{};
  report.used = true;
  std::optional<std::int64_t> given;  // set when the replanned plan is kept
  const auto done = [&] {
    report.kept = given.has_value();
    report.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return given;
  };
  std::optional<std::vector<DensePath>> first = dense(graph.grid(), moves, first_half),
                                        staged = dense(graph.grid(), moves, paths);
  if (!first || !staged || first->size() != inst.size() || staged->size() != inst.size()) return done();
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if ((*first)[i].front() != moves.id(inst.starts[i]) || (*staged)[i].back() != moves.id(inst.goals[i]))
      return done();
  }
  const std::int64_t before = flowtime(*staged);
  Replanner replanner(graph, moves, inst, std::move(*first), std::move(*staged), dist, limits, report);
  const std::vector<std::int32_t> order = replanner.order();
  const bool finished = replanner.first_pass(order) && replanner.settle(order);
  replanner.count(report);
  if (!finished) {
    // The time, or the pace of the first pass (it gives up before any round), ended it; else
    // the rounds ran out with robots still stuck.
    report.cut_short = report.rounds == 0 || (limits.time_up && limits.time_up());
    return done();
  }
  report.flowtime = flowtime(replanner.paths());
  if (report.flowtime >= before) return done();
  paths = cell_paths(moves, replanner.paths());
  given = before;
  return done();
}

}  // namespace tracs::improve_detail
