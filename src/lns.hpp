// The large neighbourhood search of plan_improvement.hpp (MAPF-LNS, Li et al., IJCAI 2021):
// one searcher's copy of the plan and of who stands where, the neighbourhood rules, and the
// replanning of one neighbourhood. improve_plan() runs one of them, or several in rounds
// (ImproveOptions::threads) that keep their copies the same between rounds.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "occupancy_table.hpp"
#include "space_time_search.hpp"
#include "tracs/goal_distances.hpp"
#include "tracs/instance.hpp"
#include "tracs/plan_improvement.hpp"
#include "tracs/rng.hpp"
#include "tracs/termination.hpp"

namespace tracs::improve_detail {

enum Rule : std::size_t { kDelayed = 0, kArea = 1, kRandom = 2 };

// How one neighbourhood is replanned: by which rule it was chosen, and whether a robot whose
// old path still fits searches only for a shorter one. That bound ends the searches that
// cannot beat the old path early (random-1, N = 1000: 1.5x the lower bound after 3.0-3.2 s
// instead of 5.2-5.9 s), but forbids a robot to give way at a cost that others make up, which
// the search needs later on (after 20 s: 1.37x against 1.33-1.34x). So both are tried, each as
// often as it has gained per state expanded. The same holds for the bound on each search's
// states: 2,000 instead of 5,000 gains more early on (random-1 after 0.5 s: 1.48x against
// 1.49x) and less later (after 5 s: 1.37x against 1.36x), so each neighbourhood draws one of
// the two the same way (random-1..25 at 0.5 s / 1 s / 2 s: median 1.489x / 1.439x / 1.397x
// against 1.497x / 1.450x / 1.399x with 5,000 alone; session 26).
struct Choice {
  Rule rule = kRandom;
  bool shorter_only = true;
  bool small_cap = false;  // each search of it may expand 2/5 of the options' states
};

class Lns {
 public:
  // `seed` for this searcher's random choices; `distance_bytes` bounds its distance tables.
  Lns(const Grid& grid, const MoveTable& moves, const Instance& inst, const ImproveOptions& options,
      std::int32_t horizon, std::uint64_t seed, std::size_t distance_bytes);
  // The same with distance tables made before (for the robots' goals, on `moves`), which it
  // takes over: the replanning before it has most of them.
  Lns(const Grid& grid, const MoveTable& moves, const ImproveOptions& options, std::int32_t horizon,
      std::uint64_t seed, GoalDistances dist);

  // Takes the plan in; false when it is not a solved plan on the graph's cells or the deadline
  // passed.
  bool load(const std::vector<std::vector<Cell>>& paths, const Instance& inst, const Termination* stop);
  std::int64_t flowtime() const;
  std::vector<std::vector<Cell>> paths() const;

  // One neighbourhood chosen, replanned and learnt from; true when it was kept.
  bool iterate(ImproveReport& report);

  // The parts of iterate(), for rounds of several searchers. choose() skips robots marked in
  // `taken` (may be null) and marks the ones it takes.
  std::vector<std::int32_t> choose(Choice& choice, std::vector<std::uint8_t>* taken);
  // Replans the group in a random order (in the order given when `shuffle` is false); keeps the
  // new paths when their sum is lower and returns the gain (0 when the old paths stay). Kept or
  // not, `old` (may be null) gets the group's old paths.
  // `max_expansions` bounds each robot's search (0: the options' bound).
  std::int64_t replan(std::vector<std::int32_t>& group, std::vector<DensePath>* old, bool shorter_only,
                      bool shuffle = true, std::size_t max_expansions = 0);
  // The bound on each search of a neighbourhood chosen as `choice`.
  std::size_t expansions_for(const Choice& choice) const;
  std::size_t last_expanded() const { return last_expanded_; }  // by the last replan()
  void learn(const Choice& choice, std::int64_t gain, std::size_t group_size, std::size_t expanded);
  // Gives robot r `path` in place of its own.
  void set_path(std::int32_t r, const DensePath& path);
  // Gives the group `fresh` if every new path fits among the others' (the group's old paths
  // left out) and lowers the flowtime; otherwise leaves everything as it was.
  bool try_commit(std::span<const std::int32_t> group, std::span<const DensePath> fresh);
  const DensePath& path(std::int32_t r) const { return paths_[static_cast<std::size_t>(r)]; }
  // The last step a path that replan() makes may end on (at most the one given at construction).
  void set_horizon(std::int32_t horizon) { horizon_ = horizon; }
  std::int32_t finish(std::int32_t r) const { return static_cast<std::int32_t>(paths_[r].size()) - 1; }
  // Robot a, the robots that cross its goal last, then those standing on one of its shortest
  // routes when it would pass there (ties at random), up to `size` robots (0: the
  // neighbourhood size of the options).
  std::vector<std::int32_t> group_around(std::int32_t a, std::size_t size = 0);

 private:
  static constexpr double kReaction = 0.01;  // MAPF-LNS's reaction factor
  static constexpr double kMinWeight = 0.01;

  // Robot r's distances to its goal, its lower bound made exact on the way.
  GoalDistances::Lazy distances(std::int32_t r);
  Rule pick_rule();
  std::vector<std::int32_t> neighbourhood(Rule rule);
  // Adds r to the group unless it is there, taken this round, or the group is full (`cap`
  // robots; 0: the neighbourhood size); false when it is full.
  bool add(std::vector<std::int32_t>& group, std::int32_t r, std::size_t cap = 0) const;
  bool taken(std::int32_t r) const {
    return taken_ != nullptr && (*taken_)[static_cast<std::size_t>(r)] != 0;
  }
  std::vector<std::int32_t> delayed_group();
  std::vector<std::int32_t> area_group();
  std::vector<std::int32_t> random_group();

  const Grid& grid_;
  const MoveTable& moves_;
  const ImproveOptions& options_;
  std::int32_t horizon_;
  Rng rng_;
  OccupancyTable occ_;
  SpaceTimeSearch search_;
  GoalDistances dist_;
  std::vector<DensePath> paths_, fresh_;
  std::vector<std::int32_t> lb_;
  std::vector<std::uint8_t> tabu_, exact_, mark_;
  const std::vector<std::uint8_t>* taken_ = nullptr;  // during choose()
  std::array<double, 3> weights_{1, 1, 1};
  std::array<double, 2> mode_weights_{1, 1};  // shorter only, free
  std::array<double, 2> cap_weights_{1, 1};   // the options' bound, 2/5 of it
  std::size_t last_expanded_ = 0;
};

}  // namespace tracs::improve_detail
