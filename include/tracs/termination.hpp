// A termination condition checked once per scheduling step, in the style of OMPL's
// PlannerTerminationCondition: a wall-clock deadline and a hard step limit.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "tracs/plan_status.hpp"

namespace tracs {

class Termination {
 public:
  using Clock = std::chrono::steady_clock;
  // time_limit_s <= 0 means no deadline; max_steps <= 0 means no step limit.
  Termination(double time_limit_s, std::int64_t max_steps, Clock::time_point start = Clock::now());

  // Why the run must stop before step `step`, or nothing when it may go on.
  std::optional<PlanStatus> check(std::int64_t step) const;
  std::int64_t max_steps() const { return max_steps_; }

 private:
  std::optional<Clock::time_point> deadline_;
  std::int64_t max_steps_;
};

}  // namespace tracs
