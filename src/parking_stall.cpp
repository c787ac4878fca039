// Why a safe-parking run (parking_pibt.hpp) stopped releasing robots, said the way the
// scheduler's watchdog says it: which robots, where, since when, and what holds them.
#include <fmt/format.h>

#include <algorithm>

#include "parking_state.hpp"

namespace tracs::parking {

namespace {
constexpr std::size_t kNamed = 4;  // robots named in the message; the rest are counted
}  // namespace

std::string SafeParking::describe_stall(const Grid& grid, std::int64_t t) {
  const auto at = [&](std::int32_t v) { return cell_text(grid, moves_->cell(v)); };
  // The first unreleased robot standing in robot i's shadow, -1 if none.
  const auto shut_in_by = [&](std::size_t i) {
    for (std::int32_t v : shadow_of(i)) {
      if (robot_at_[v] >= 0) return robot_at_[v];
    }
    return std::int32_t{-1};
  };
  std::vector<std::size_t> left;
  std::size_t on_goal = 0, releasable = 0;
  std::fill(robot_at_.begin(), robot_at_.end(), -1);
  for (std::size_t i = 0; i < goal_.size(); ++i) {
    if (parked_[i]) continue;
    left.push_back(i);
    robot_at_[pos_[i]] = static_cast<std::int32_t>(i);
    on_goal += pos_[i] == goal_[i];
    releasable += statically_releasable(i);
  }
  std::string s = fmt::format("of the {} left, {} stand on their goals and {} could park on theirs",
                              left.size(), on_goal, releasable);
  // The robots that have waited longest first.
  std::stable_sort(left.begin(), left.end(),
                   [&](std::size_t a, std::size_t b) { return moved_at_[a] < moved_at_[b]; });
  for (std::size_t k = 0; k < std::min(left.size(), kNamed); ++k) {
    const std::size_t i = left[k];
    s += fmt::format("; robot {} ", i);
    if (pos_[i] == goal_[i]) {
      s += fmt::format("on its goal {}", at(goal_[i]));
      if (const std::int32_t j = goal_cut_off_by(i); j >= 0) {
        s += fmt::format(" would cut off robot {}'s goal {}", j, at(goal_[static_cast<std::size_t>(j)]));
      } else if (const std::int32_t k = shut_in_by(i); k >= 0) {
        s += fmt::format(" would shut in robot {} at {}", k, at(pos_[static_cast<std::size_t>(k)]));
      }
    } else {
      const std::uint32_t d = dist_.get(i, pos_[i]);
      s += fmt::format("at {} (goal {}, ", at(pos_[i]), at(goal_[i])) +
           (d == kUnreachable ? std::string("no way there)") : fmt::format("{} steps away)", d));
    }
    s += moved_at_[i] < t ? fmt::format(", not moved since step {}", moved_at_[i]) : std::string(", moving");
  }
  if (left.size() > kNamed) s += fmt::format("; and {} more", left.size() - kNamed);
  return s;
}

}  // namespace tracs::parking
