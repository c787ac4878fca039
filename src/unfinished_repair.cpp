// Repairing a run left a few robots short (unfinished_repair.hpp).
#include "tracs/unfinished_repair.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

#include "occupancy_table.hpp"
#include "planner_parts.hpp"
#include "space_time_search.hpp"
#include "tracs/goal_distances.hpp"

namespace tracs {
namespace {

using improve_detail::DensePath;
using improve_detail::OccupancyTable;

class Repair {
 public:
  Repair(const MoveTable& moves, const Instance& inst, const RepairOptions& options, const Termination& stop,
         std::vector<DensePath>& paths)
      : moves_(moves),
        inst_(inst),
        options_(options),
        stop_(stop),
        paths_(paths),
        occ_(moves.size()),
        search_(moves),
        dist_(moves, moves.ids(inst.goals)),
        owner_(static_cast<std::size_t>(moves.size()), -1) {
    dist_.set_memory_bound(options.memory_mb << 20);
    limits_ = {improve_detail::search_horizon(&stop),
               options.max_expansions > 0
                   ? options.max_expansions
                   : improve_detail::default_max_expansions(static_cast<std::size_t>(moves.size())),
               1000};
    for (std::size_t i = 0; i < inst.size(); ++i) {
      owner_[static_cast<std::size_t>(moves.id(inst.goals[i]))] = static_cast<std::int32_t>(i);
      if (!paths[i].empty()) occ_.add(static_cast<std::int32_t>(i), paths[i]);
    }
  }

  // Robot r (without a path) planned alone, or else with the robots parked in its way; false
  // when neither worked (r is left without a path, everyone else as before).
  bool repair(std::int32_t r, RepairReport& report) {
    if (plan(r)) {
      ++report.direct;
      return true;
    }
    const std::vector<std::int32_t> in_way = options_.group > 0 ? blockers(r) : std::vector<std::int32_t>{};
    if (in_way.empty() || !plan_group(r, in_way)) return false;
    ++report.grouped;
    report.moved += in_way.size();
    return true;
  }

 private:
  // A path for r among everyone in the table, added to it; false (r without a path) if none.
  bool plan(std::int32_t r) {
    const auto i = static_cast<std::size_t>(r);
    const bool found = search_.plan(occ_, dist_.lazy(i), moves_.id(inst_.starts[i]),
                                    moves_.id(inst_.goals[i]), limits_, paths_[i]);
    if (found) {
      occ_.add(r, paths_[i]);
    } else {
      paths_[i].clear();
    }
    return found;
  }

  // The robots with a path whose goals lie on one shortest way from r's start to its goal
  // (first moves first on ties), nearest r's goal first, at most options_.group of them.
  std::vector<std::int32_t> blockers(std::int32_t r) {
    const auto i = static_cast<std::size_t>(r);
    const GoalDistances::Lazy d = dist_.lazy(i);
    const std::int32_t goal = moves_.id(inst_.goals[i]);
    std::vector<std::int32_t> out;
    for (std::int32_t v = moves_.id(inst_.starts[i]); v != goal;) {
      const auto next = std::find_if(moves_.out(v).begin(), moves_.out(v).end(),
                                     [&](std::int32_t w) { return d.at(w) + 1 == d.at(v); });
      if (next == moves_.out(v).end()) break;  // unreachable: the search said so already
      v = *next;
      const std::int32_t o = owner_[static_cast<std::size_t>(v)];
      if (o >= 0 && !paths_[static_cast<std::size_t>(o)].empty()) out.push_back(o);
    }
    std::reverse(out.begin(), out.end());
    if (out.size() > options_.group) out.resize(options_.group);
    return out;
  }

  // r first, then the robots in its way; all or nothing.
  bool plan_group(std::int32_t r, const std::vector<std::int32_t>& in_way) {
    std::vector<DensePath> old;
    for (const std::int32_t o : in_way) {
      old.push_back(paths_[static_cast<std::size_t>(o)]);
      occ_.remove(o, old.back());
    }
    std::size_t planned = 0;  // of in_way
    bool ok = plan(r);
    for (; ok && planned < in_way.size(); ++planned) {
      // A group's searches on a big map can take a while: the deadline ends it, undone.
      if (stop_.time_up() || !plan(in_way[planned])) {
        ok = false;
        break;
      }
    }
    if (ok) return true;
    if (!paths_[static_cast<std::size_t>(r)].empty()) occ_.remove(r, paths_[static_cast<std::size_t>(r)]);
    paths_[static_cast<std::size_t>(r)].clear();
    for (std::size_t k = 0; k < in_way.size(); ++k) {
      const auto o = static_cast<std::size_t>(in_way[k]);
      if (k < planned) occ_.remove(in_way[k], paths_[o]);
      paths_[o] = old[k];
      occ_.add(in_way[k], paths_[o]);
    }
    return false;
  }

  const MoveTable& moves_;
  const Instance& inst_;
  const RepairOptions& options_;
  const Termination& stop_;
  std::vector<DensePath>& paths_;  // empty: a robot short, not planned yet
  OccupancyTable occ_;
  improve_detail::SpaceTimeSearch search_;
  GoalDistances dist_;
  improve_detail::SearchLimits limits_;
  std::vector<std::int32_t> owner_;  // per cell, the robot whose goal it is, or -1
};

}  // namespace

bool repair_unfinished(const RoutingGraph& graph, const Instance& inst, const RepairOptions& options,
                       const Termination& stop, ScheduleResult& sched, RepairReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  report = RepairReport{};
  report.used = true;
  const auto done = [&](bool solved) {
    report.solved = solved;
    report.ms = plan_detail::ms_since(t0);
    return solved;
  };
  const MoveTable moves(graph);
  std::vector<DensePath> paths(inst.size());
  std::vector<std::int32_t> short_of;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    if (sched.finish[i] < 0) {
      short_of.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    std::optional<DensePath> d = improve_detail::dense_path(graph.grid(), moves, sched.solution.paths[i]);
    if (!d) return done(false);
    paths[i] = std::move(*d);
  }
  report.unfinished = short_of.size();
  Repair repair(moves, inst, options, stop, paths);
  // Twice: a robot that found no way may find one once the others have theirs.
  std::vector<std::int32_t> left;
  for (int pass = 0; pass < 2 && !short_of.empty(); ++pass) {
    left.clear();
    for (const std::int32_t r : short_of) {
      if (stop.time_up()) return done(false);
      if (!repair.repair(r, report)) left.push_back(r);
    }
    short_of.swap(left);
  }
  if (!short_of.empty()) return done(false);
  sched.solution.paths = improve_detail::cell_paths(moves, paths);
  sched.status = PlanStatus::kSolved;
  sched.message.clear();
  plan_detail::read_finish(inst, Variant::kStay, sched.solution.paths, sched.finish);
  return done(true);
}

}  // namespace tracs
