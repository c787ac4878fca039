#include "tracs/termination.hpp"

#include <algorithm>

namespace tracs {

std::string_view to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kTimeLimit:
      return "time_limit";
    case PlanStatus::kStepLimit:
      return "step_limit";
    case PlanStatus::kNoProgress:
      return "no_progress";
    case PlanStatus::kNoRoute:
      return "no_route";
    case PlanStatus::kInvalidPlan:
      return "invalid_plan";
  }
  return "unknown";
}

Termination::Termination(double time_limit_s, std::int64_t max_steps, Clock::time_point start)
    : max_steps_(max_steps) {
  // Beyond ~30 years the deadline would overflow the clock's 64-bit count (undefined
  // behaviour in the conversion); such a limit, like NaN or <= 0, means none.
  constexpr double kMaxLimit = 1e9;
  if (time_limit_s > 0 && time_limit_s <= kMaxLimit) {
    deadline_ =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit_s));
  }
}

Termination Termination::share_of_left(double share, Clock::time_point now) const {
  if (!deadline_ || !(share < 1)) return *this;
  Termination t = *this;
  const auto left = *deadline_ > now ? *deadline_ - now : Clock::duration::zero();
  t.deadline_ = now + std::chrono::duration_cast<Clock::duration>(left * std::max(share, 0.0));
  return t;
}

std::optional<PlanStatus> Termination::check(std::int64_t step) const {
  if (max_steps_ > 0 && step >= max_steps_) return PlanStatus::kStepLimit;
  if (time_up()) return PlanStatus::kTimeLimit;
  return std::nullopt;
}

}  // namespace tracs
