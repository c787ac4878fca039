// Priority Inheritance with Backtracking (Okumura, Machida, Defago & Tamura, "Priority
// inheritance with backtracking for iterative multi-agent path finding", AIJ 2022), one step at
// a time over the routing graph's allowed moves: robots in priority order take the free next
// cell closest to their goal; a robot that wants an occupied cell pushes its occupant, which
// inherits the priority and must move on (or the requester tries its next choice).
//
// Used as LaCAM's configuration generator (lacam.hpp). The one-way aisles mean a pushed robot
// usually has a single way out, forwards; two robots never trade cells in one step.
//
// One addition for `stay`: a robot does not step onto its goal while that cell lies on another
// robot's way to its own goal (it waits next to it instead, unless pushed). In one-way aisles a
// robot parked too early must be pushed off and drive a whole loop back, and that loop pushes
// off the next parked robot.
//
// With `swap` on, a robot may back away and pull along a robot that must pass it, as LaCAM3
// does (src/pibt_swap.hpp); without it two robots cannot pass in a two-way corridor.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "tracs/goal_distances.hpp"
#include "tracs/rng.hpp"
#include "tracs/solution.hpp"

namespace tracs {

// A configuration: the dense cell (MoveTable id) of every robot, kGone for a vanished one.
inline constexpr std::int32_t kGone = -1;
using Config = std::vector<std::int32_t>;

class Pibt {
 public:
  Pibt(const MoveTable& moves, GoalDistances& dist, std::vector<std::int32_t> goals, Variant variant,
       std::uint64_t seed, bool swap = true);

  // The next configuration after `from`. `fixed` pins robots to cells first (LaCAM's
  // constraints); the rest move by PIBT in `order` (highest priority first). Returns false when
  // the pins collide or a robot cannot be placed. Under kVanish a robot on its goal in `from`
  // is gone in `to`.
  bool step(std::span<const std::int32_t> from, std::span<const std::pair<std::int32_t, std::int32_t>> fixed,
            std::span<const std::int32_t> order, Config& to);

 private:
  bool push(std::int32_t i);  // PIBT for robot i; true when it found a cell
  void clear();
  void mark_demand();                             // stay: cells on the robots' greedy ways to their goals
  void count_from(std::size_t i, std::size_t k);  // robot i's way counted from its k-th cell
  void trace_way(std::size_t i, std::int32_t v);

  const MoveTable* moves_;
  GoalDistances* dist_;
  std::vector<std::int32_t> goals_;
  Variant variant_;
  bool swap_;
  Rng rng_;
  std::vector<std::int32_t> occ_now_, occ_next_;  // per dense cell: robot or -1
  std::vector<std::int32_t> now_, next_;          // per robot: cell, -1 if none (yet)
  std::vector<std::int32_t> touched_;             // cells to clear before the next step
  std::vector<double> tie_;                       // per dense cell: random tie-breaker
  // Per dense cell: how many robots' greedy ways pass it this step.
  std::vector<std::int32_t> demand_;
  // Per robot: its greedy way from way_from_ (cells after it, up to before the goal), and
  // counted_from_, the first cell of it counted in demand_ (way size: none). The way from a cell
  // never changes and a robot mostly moves along it, so it is traced once, and a step moves the
  // counted part by the robot's few cells instead of marking every way again (LaCAM calls
  // step() for configurations in any order; each robot's change is applied, however far).
  std::vector<std::vector<std::int32_t>> way_;
  std::vector<std::int32_t> way_from_;
  std::vector<std::size_t> counted_from_;
  std::vector<std::int32_t> counted_at_;  // per robot: the cell counted for (kNotCounted: none)
  static constexpr std::int32_t kNotCounted = -2;
};

}  // namespace tracs
