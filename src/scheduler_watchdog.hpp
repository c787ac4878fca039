// The no-progress watchdog of the EdgeScheduler: bounded waits turn a deadlock or a livelock
// into a failure that names robots, cells and the step since which nothing happened.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scheduler_state.hpp"

namespace tracs::sched {

class Watchdog {
 public:
  explicit Watchdog(const State& s);
  void observe(const State& s, bool moved);
  // A failure message when a bound was passed, else nothing.
  std::optional<std::string> check(const State& s) const;

 private:
  std::int64_t stall_bound_;
  std::int64_t livelock_bound_;
  std::int64_t last_move_ = 0;
  std::int64_t last_finish_ = 0;
  std::int32_t best_finished_ = 0;
};

// "robot 3 at (4,5) waits for (5,5) held by robot 7 (parked); ..." for up to `limit` robots.
std::string describe_unfinished(const State& s, int limit);

}  // namespace tracs::sched
