// A termination condition in the style of OMPL's PlannerTerminationCondition: a wall-clock
// deadline and a hard step limit. The scheduler checks it once per step; every other phase of
// a run (graph construction, routing, metrics, validation, writing) polls time_up() at a
// bounded interval so that --time-limit holds for the whole run.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "tracs/plan_status.hpp"

namespace tracs {

class Termination {
 public:
  using Clock = std::chrono::steady_clock;
  // time_limit_s <= 0 (or NaN, or above 1e9 s) means no deadline; max_steps <= 0 means no
  // step limit.
  Termination(double time_limit_s, std::int64_t max_steps, Clock::time_point start = Clock::now());

  // Why the run must stop before step `step`, or nothing when it may go on.
  std::optional<PlanStatus> check(std::int64_t step) const;
  // The deadline has passed (thread-safe: reads the clock only).
  bool time_up() const { return deadline_ && Clock::now() >= *deadline_; }
  std::int64_t max_steps() const { return max_steps_; }
  // The same deadline without a step limit.
  Termination without_step_limit() const {
    Termination t = *this;
    t.max_steps_ = 0;
    return t;
  }
  std::optional<Clock::time_point> deadline() const { return deadline_; }
  // The same step limit with the deadline at `share` (0..1) of the time left after `now`: for
  // a phase that must leave the rest to the ones after it. Without a deadline, or with a share
  // of 1 or more, the same condition.
  Termination share_of_left(double share, Clock::time_point now = Clock::now()) const;

 private:
  std::optional<Clock::time_point> deadline_;
  std::int64_t max_steps_;
};

}  // namespace tracs
