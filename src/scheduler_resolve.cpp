// One step's moves: each contested cell goes to the head of its queue (longest waiting, then
// lowest id), then every winner moves iff its target is free or the target's occupant moves.
// Each cell has at most one winner, so the "waits for" relation is a set of disjoint chains and
// cycles: a chain moves iff its last robot moves; a cycle of 3+ robots rotates; a cycle of 2
// would be a swap and stays.
#include "scheduler_state.hpp"

namespace tracs::sched {

void resolve_claims(State& s) {
  const auto n = static_cast<std::int32_t>(s.robots.size());
  for (std::int32_t i = 0; i < n; ++i) {
    if (s.req[i] != Request::kAsked) continue;
    const Cell c = s.want[i];
    if (s.claim_step[c] != s.t) {
      s.claim_step[c] = s.t;
      s.claim[c] = i;
      continue;
    }
    const std::int32_t j = s.claim[c];
    if (s.robots[i].wait > s.robots[j].wait) {  // ids rise with i, so ties keep the lower id
      s.req[j] = Request::kLost;
      s.claim[c] = i;
    } else {
      s.req[i] = Request::kLost;
    }
  }
}

void resolve_chains(State& s) {
  const auto n = static_cast<std::int32_t>(s.robots.size());
  for (std::int32_t i = 0; i < n; ++i) {
    if (s.req[i] != Request::kAsked) continue;
    s.stack.clear();
    std::int32_t cur = i;
    Request outcome = Request::kStays;
    for (;;) {
      const Request rq = s.req[cur];
      if (rq == Request::kMoves || rq == Request::kStays) {
        outcome = rq;
        break;
      }
      if (rq == Request::kOnStack) {  // a cycle closes at cur
        const std::int32_t at = s.stack_at[cur];
        const auto len = static_cast<std::int32_t>(s.stack.size()) - at;
        outcome = len >= 3 ? Request::kMoves : Request::kStays;
        break;
      }
      if (rq != Request::kAsked) {  // no request, held or lost: it stays where it is
        outcome = Request::kStays;
        break;
      }
      s.req[cur] = Request::kOnStack;
      s.stack_at[cur] = static_cast<std::int32_t>(s.stack.size());
      s.stack.push_back(cur);
      const std::int32_t occupant = s.occ[s.want[cur]];
      if (occupant < 0) {
        outcome = Request::kMoves;
        break;
      }
      cur = occupant;
    }
    // Everything on the stack is one chain (possibly ending in the cycle): one outcome.
    for (std::int32_t r : s.stack) s.req[r] = outcome;
  }
}

}  // namespace tracs::sched
