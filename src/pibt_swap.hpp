// PIBT's swap emulation, shared by PIBT (pibt.cpp) and safe parking (parking_pibt.cpp), after
// LaCAM3 (Okumura, "Engineering LaCAM*: Towards Real-Time, Large-Scale, and Near-Optimal
// Multi-Agent Pathfinding", AAMAS 2024). PIBT alone never lets two robots pass in a corridor:
// the one ahead is pushed back step by step. Here, when robot i's best next cell holds a robot
// that needs i's cell and the two cannot pass where they stand, i backs away instead and pulls
// that robot along until a branch cell lets them pass. i also pulls a neighbour behind it that
// must get through where i is going. Only moves the graph allows are used, so on one-way lanes
// the first case never applies.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "tracs/goal_distances.hpp"

namespace tracs {

// Dist: (robot, dense cell) -> moves to the robot's goal.
template <class Dist>
class SwapRule {
 public:
  // occ: per cell, the robot there now (-1: none); goals and next: per robot (next -1: undecided);
  // walls: per cell, nonzero where nobody may go (nullptr: none).
  SwapRule(const MoveTable& moves, const std::vector<std::int32_t>& occ,
           const std::vector<std::int32_t>& goals, const std::vector<std::int32_t>& next, Dist dist,
           const std::vector<std::uint8_t>* walls = nullptr)
      : moves_(moves), occ_(occ), goals_(goals), next_(next), dist_(dist), walls_(walls) {}

  // The robot that robot i (at v, best next cell `best`) should pull into v, or -1.
  std::int32_t partner(std::int32_t i, std::int32_t v, std::int32_t best) const {
    const std::int32_t j = occ_[best];
    if (j >= 0 && j != i && next_[j] == -1 && has_move(best, v) && required(i, j, v, best) &&
        possible(best, v)) {
      return j;
    }
    if (best == v) return -1;
    for (std::int32_t w : moves_.in(v)) {
      const std::int32_t k = occ_[w];
      if (k >= 0 && w != best && next_[k] == -1 && required(k, i, v, best) && possible(best, v)) return k;
    }
    return -1;
  }

 private:
  bool has_move(std::int32_t from, std::int32_t to) const {
    const auto out = moves_.out(from);
    return std::find(out.begin(), out.end(), to) != out.end();
  }

  // Moves out of c other than to `back`, not counting a dead end a robot rests on as its goal.
  int side_exits(std::int32_t c, std::int32_t back, std::int32_t& other) const {
    int n = 0;
    for (std::int32_t u : moves_.out(c)) {
      const std::int32_t k = occ_[u];
      if (u == back || (walls_ != nullptr && (*walls_)[u] != 0)) continue;
      if (moves_.out(u).size() == 1 && k >= 0 && goals_[k] == u) continue;
      other = u;
      ++n;
    }
    return n;
  }

  // Walks on from the puller's cell while the pusher gets closer that way; a branch cell
  // there means they can pass without a swap. Then: do both want to pass each other?
  bool required(std::int32_t pusher, std::int32_t puller, std::int32_t at_pusher,
                std::int32_t at_puller) const {
    const auto dp = [&](std::int32_t c) { return dist_(pusher, c); };
    for (std::int32_t hop = 0; dp(at_puller) < dp(at_pusher) && hop < moves_.size(); ++hop) {
      std::int32_t next = -1;
      const int n = side_exits(at_puller, at_pusher, next);
      if (n >= 2) return false;
      if (n == 0) break;
      at_pusher = at_puller;
      at_puller = next;
    }
    return dist_(puller, at_pusher) < dist_(puller, at_puller) &&
           (dp(at_pusher) == 0 || dp(at_puller) < dp(at_pusher));
  }

  // Backing away from at_pusher, the puller reaches a branch cell before a dead end.
  bool possible(std::int32_t at_pusher, std::int32_t at_puller) const {
    const std::int32_t origin = at_pusher;
    for (std::int32_t hop = 0; at_puller != origin && hop < moves_.size(); ++hop) {
      std::int32_t next = -1;
      const int n = side_exits(at_puller, at_pusher, next);
      if (n >= 2) return true;
      if (n == 0) return false;
      at_pusher = at_puller;
      at_puller = next;
    }
    return false;
  }

  const MoveTable& moves_;
  const std::vector<std::int32_t>& occ_;
  const std::vector<std::int32_t>& goals_;
  const std::vector<std::int32_t>& next_;
  Dist dist_;
  const std::vector<std::uint8_t>* walls_;
};

}  // namespace tracs
