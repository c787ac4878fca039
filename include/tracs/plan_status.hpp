// How a planning run ended (SPEC §3.3: a run ends in a valid solution or says why not).
#pragma once

#include <string_view>

namespace tracs {

enum class PlanStatus {
  kSolved,       // every robot at its goal (stay) or vanished at it (vanish)
  kTimeLimit,    // the wall-clock limit passed first
  kStepLimit,    // the step limit passed first
  kNoProgress,   // the watchdog saw no progress for its bound (deadlock or livelock)
  kNoRoute,      // some robot has no route along the allowed moves
  kInvalidPlan,  // internal error: the independent validator rejected the plan
};

std::string_view to_string(PlanStatus s);

}  // namespace tracs
