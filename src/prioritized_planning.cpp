// Prioritized planning with priority promotion (prioritized_planning.hpp).
#include "tracs/prioritized_planning.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <optional>

#include "occupancy_table.hpp"
#include "space_time_search.hpp"
#include "tracs/goal_distances.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

using improve_detail::cell_paths;
using improve_detail::DensePath;
using improve_detail::OccupancyTable;
using improve_detail::search_horizon;
using improve_detail::SearchLimits;
using improve_detail::SpaceTimeSearch;

// One priority order after another over the same tables. An order changes only from the
// place a robot was promoted to, and the robots before that place keep their paths (the same
// robots in the same order get the same searches), so the table keeps them and planning goes
// on from there.
class Prioritizer {
 public:
  Prioritizer(const MoveTable& moves, const Instance& inst, const PrioritizedOptions& options)
      : moves_(moves),
        occ_(moves.size()),
        search_(moves),
        dist_(moves, moves.ids(inst.goals)),
        starts_(moves.ids(inst.starts)),
        goals_(moves.ids(inst.goals)),
        paths_(inst.size()),
        order_(inst.size()) {
    dist_.set_memory_bound(options.table_memory_mb << 20);
    std::iota(order_.begin(), order_.end(), 0);
  }

  // Plans the order from place `from` on (the robots before it are in the table) and returns
  // the place of the first robot that found no path (the fleet's size: solved), or where the
  // deadline of `own` (its share of `stop`'s) or the budget of `report.expanded` ended the
  // pass (`ended` then set).
  std::size_t plan(std::size_t from, const SearchLimits& limits, std::size_t budget, const Termination& own,
                   const Termination& stop, PrioritizedReport& report, std::optional<PlanStatus>& ended) {
    std::size_t k = from;
    for (; k < order_.size(); ++k) {
      if (own.time_up()) {  // its share of the time (kNoProgress), or all of it
        ended = stop.time_up() ? PlanStatus::kTimeLimit : PlanStatus::kNoProgress;
        break;
      }
      if (report.expanded >= budget) {
        ended = PlanStatus::kNoProgress;
        break;
      }
      const std::int32_t r = order_[k];
      const auto i = static_cast<std::size_t>(r);
      const bool found = search_.plan(occ_, dist_.lazy(i), starts_[i], goals_[i], limits, paths_[i]);
      report.expanded += search_.expanded();
      if (!found) break;
      occ_.add(r, paths_[i]);
    }
    return k;
  }

  // The robot at place k found no path: it moves to a random earlier place, which is returned;
  // the robots from there to k leave the table.
  std::size_t promote(std::size_t k, Rng& rng) {
    const std::size_t to = rng.below(k);
    for (std::size_t j = to; j < k; ++j) occ_.remove(order_[j], paths_[static_cast<std::size_t>(order_[j])]);
    const auto at = static_cast<std::ptrdiff_t>(k);
    std::rotate(order_.begin() + static_cast<std::ptrdiff_t>(to), order_.begin() + at,
                order_.begin() + at + 1);
    return to;
  }

  std::int32_t robot_at(std::size_t k) const { return order_[k]; }

  std::vector<std::vector<Cell>> paths() const { return cell_paths(moves_, paths_); }

 private:
  const MoveTable& moves_;
  OccupancyTable occ_;
  SpaceTimeSearch search_;
  GoalDistances dist_;
  std::vector<std::int32_t> starts_, goals_;
  std::vector<DensePath> paths_;
  std::vector<std::int32_t> order_;
};

SearchLimits search_limits(const RoutingGraph& graph, const PrioritizedOptions& options,
                           const Termination& stop) {
  SearchLimits limits;
  limits.horizon = search_horizon(&stop);
  limits.max_expansions = options.search_expansions > 0
                              ? options.search_expansions
                              : improve_detail::default_max_expansions(graph.grid().free_count());
  return limits;
}

}  // namespace

PrioritizedReport plan_prioritized(const RoutingGraph& graph, const Instance& inst,
                                   const PrioritizedOptions& options, const Termination& stop,
                                   std::vector<std::vector<Cell>>& paths) {
  const auto t0 = std::chrono::steady_clock::now();
  const Termination own = stop.share_of_left(options.time_share, t0);
  PrioritizedReport report;
  report.used = true;
  const MoveTable moves(graph);
  const SearchLimits limits = search_limits(graph, options, own);
  Prioritizer pp(moves, inst, options);
  Rng rng(options.seed);
  const std::size_t budget =
      std::min(options.max_expansions, options.per_robot_cell * inst.size() * graph.grid().free_count());
  std::optional<PlanStatus> ended;
  for (std::size_t from = 0;;) {
    ++report.orders;
    const std::size_t placed = pp.plan(from, limits, budget, own, stop, report, ended);
    report.most_planned = std::max(report.most_planned, placed);
    if (placed == inst.size()) break;
    if (!ended) report.last_failed = pp.robot_at(placed);
    if (!ended && placed == 0) ended = PlanStatus::kNoProgress;  // the first robot alone: no order helps
    if (ended) break;
    from = pp.promote(placed, rng);
  }
  report.status = ended.value_or(PlanStatus::kSolved);
  if (report.status == PlanStatus::kSolved) {
    paths = pp.paths();
  } else {
    paths.assign(inst.size(), {});  // a valid plan that moves nobody
    for (std::size_t i = 0; i < inst.size(); ++i) paths[i].push_back(inst.starts[i]);
  }
  report.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace tracs
