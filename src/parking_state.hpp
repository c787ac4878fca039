// Private state of one safe-parking run (parking_pibt.hpp): the release rule and its bookkeeping
// (parking_release.cpp), the reservations of robots about to park (parking_claims.cpp) and
// PIBT over what is left (parking_pibt.cpp). Cells are MoveTable dense ids.
//
// Reachability is measured through one reference cell `ref_` that is nobody's goal, so it is
// never walled: "robot j can go on" means its cell reaches ref_ and ref_ reaches its goal. One
// forward and one backward BFS from ref_ answer that for every robot at once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracs/goal_distances.hpp"
#include "tracs/parking_pibt.hpp"
#include "tracs/rng.hpp"

namespace tracs::parking {

inline constexpr std::uint32_t kUnreachable = GoalDistances::kUnreachable;
inline constexpr std::uint32_t kClosed = kUnreachable - 1;  // reachable, but not for now
using Mask = std::vector<std::uint8_t>;

class SafeParking {
 public:
  SafeParking(const MoveTable& moves, std::vector<std::int32_t> starts, std::vector<std::int32_t> goals,
              const ParkingOptions& options);

  // One step: releases, reservations, then every unreleased robot moves by PIBT.
  void step(std::int64_t t);
  const std::vector<std::int32_t>& positions() const { return pos_; }
  std::size_t parked() const { return parked_count_; }
  bool all_at_goal() const;
  void report(ParkingReport& rep) const;
  // Why nobody was released lately (parking_stall.cpp): the robots left, as a message.
  std::string describe_stall(const Grid& grid, std::int64_t t);

 private:
  // parking_release.cpp
  void reach(Mask& mark, bool forward);
  bool path_exists(std::int32_t from, std::int32_t to);
  std::int32_t goal_cut_off_by(std::size_t i);
  std::int32_t goal_cut_off_by_walls();
  bool goals_stay_reachable(std::size_t i);
  bool statically_releasable(std::size_t i);
  bool try_release(std::size_t i);
  void commit_release(const std::vector<std::size_t>& group);
  void release_phase(std::int64_t t);
  void label_pockets();
  void count_pocket_loads();
  // parking_claims.cpp
  const std::vector<std::int32_t>& shadow_of(std::size_t i);
  bool wants_claim(std::size_t i);
  bool claim_can_release(std::size_t i, const std::vector<std::int32_t>& w);
  void unclaim(std::size_t i);
  void update_claims(std::int64_t t);
  // parking_pibt.cpp
  std::uint32_t cost(std::size_t i, std::int32_t u);
  bool push(std::int32_t i);

  const MoveTable* moves_;
  ParkingOptions opt_;
  std::vector<std::int32_t> pos_, goal_;
  GoalDistances dist_;
  std::int32_t ref_ = -1;
  std::int64_t version_ = 0;  // parks so far (events): tables and caches are stamped with it
  std::size_t parked_count_ = 0;

  Mask parked_;     // per robot
  Mask blocked_;    // per cell: a parked robot stands there
  Mask fwd_, bwd_;  // per cell: reached from / reaches ref_, with the current walls
  Mask trial_fwd_, trial_bwd_;
  std::vector<std::int64_t> table_ver_;   // per robot: version its distance table started at
  std::vector<std::int64_t> static_ver_;  // per robot: cache of statically_releasable
  Mask static_ok_;
  std::vector<std::int64_t> checked_ver_, checked_step_;  // per robot: last release test

  std::vector<std::int32_t> pocket_;    // per cell: dead-end group (-1: reaches ref_)
  std::vector<int> pocket_load_;        // per group: unreleased robots inside or entering
  std::vector<std::int32_t> robot_at_;  // per cell: unreleased robot there (-1: none)

  std::vector<std::int32_t> claim_owner_;          // per cell: reserving robot (-1: none)
  std::vector<std::vector<std::int32_t>> shadow_;  // per robot, sorted cells
  std::vector<std::int64_t> shadow_ver_, claim_step_;
  Mask claimed_;

  // PIBT
  std::vector<float> priority_;
  std::vector<std::int32_t> occ_, occ_next_, next_, order_;
  std::vector<std::int64_t> moved_at_;  // per robot: the last step it moved in
  std::vector<double> tie_;

  // scratch
  std::vector<std::int32_t> queue_, walled_;
  std::vector<std::uint32_t> stamp_of_;
  std::uint32_t stamp_ = 0;

  std::size_t group_parks_ = 0, release_tests_ = 0;
};

}  // namespace tracs::parking
