// A bounded polish of `stay` plans (our addition, not in the TRACS paper), by default: the
// improvement phase of plan_improvement.hpp for a fixed number of neighbourhoods on a plan whose
// flowtime is far above the lower bound, or else that phase's replanning of a staged plan from
// its first half where that is cheap (below).
//
// Such plans come mostly from the searches that finish what the scheduler leaves (lacam.hpp):
// on the 1,014 solved `stay` runs of stress seeds 1-2,000, 143 plans were above 3x the lower
// bound and 28 above 10x (seed 661: 10 robots on a 16x5 ring, flowtime 31,088 against a bound
// of 55). The phase's delayed-robot neighbourhoods take most of that detour out. It is kept
// off plans near the bound, where a few hundred neighbourhoods gain little for their time
// (warehouse-10-20-10-2-1 at N = 1000: 2.22x in about 26 ms; --improve is the anytime phase).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/plan_improvement.hpp"
#include "tracs/routing_graph.hpp"
#include "tracs/termination.hpp"

namespace tracs {

// It runs only where its neighbourhoods can take each robot in about twice (robots <= iterations
// x neighbourhood size / 2; 800 with the defaults): on the 207x457 preset at 9,951 robots
// (3.6x) 200 neighbourhoods took 1.8 s for 0.6% less flowtime, and the stress runs have at most
// 577 robots.
//
// A staged plan (staging.hpp) within the factor is instead replanned from its first half (as by
// ImproveOptions::replan_first_half, untimed) where robots x free cells <= replan_up_to: on
// warehouse-10-20-10-2-1 at N = 500 (random-1..25, session 28) that took the median plan from
// 1.93x to 1.45x the lower bound for 34 ms more (12 -> 46 ms). The replanning's time grows with
// both (about 12 ns per robot and cell there at N = 500, 26 ns at N = 1,000, where it would take
// the 25 ms plan to about 160 ms: the bound of 4,000,000 keeps it to N <= 701 there).
struct PolishOptions {
  double above = 3.0;                    // runs when flowtime > above x the lower bound (<= 0: never)
  std::size_t iterations = 200;          // neighbourhoods (deterministic: no time bound but the deadline)
  std::size_t replan_up_to = 4'000'000;  // robots x free cells (0: never replans)
  // A plan still above the factor after them gets as many neighbourhoods again of this many
  // robots (0: none), on fleets they cover twice as well.
  std::size_t retry_neighborhood = 4;
};

// True when the polish replans a staged plan of `robots` on `grid` (PolishOptions::replan_up_to).
bool polish_replans(const PolishOptions& options, const Grid& grid, std::size_t robots);

// True when `flowtime` is above `factor` times the sum of the robots' grid distances (the lower
// bound of SPEC §2). Cheap when it is not: the sum of Manhattan distances bounds that sum from
// below, and the grid searches stop once their sum is large enough. False when `stop`'s
// deadline passes first.
bool flowtime_above_bound(const Grid& grid, const Instance& inst, std::int64_t flowtime, double factor,
                          const Termination* stop);

// `paths`: a solved `stay` plan; `finish[i]`: robot i's finish step in it; `first_half`: where
// staging made it, its first half (as for improve_plan()), else null. A plan above the factor,
// on a fleet small enough (above), gets `options`' iterations of improve_plan() with `search`'s
// neighbourhood size, search bound and seed (one searcher), and when it is still above the factor
// as many more of `options.retry_neighborhood` robots. Else a staged plan where
// polish_replans() is replanned from its first half. The report's `used` says whether either
// ran (`iterations` > 0 or `replan.used` says which).
ImproveReport polish_plan(const RoutingGraph& graph, const Instance& inst,
                          std::vector<std::vector<Cell>>& paths, const std::vector<std::int64_t>& finish,
                          const PolishOptions& options, const ImproveOptions& search, const Termination* stop,
                          const std::vector<std::vector<Cell>>* first_half = nullptr);

}  // namespace tracs
