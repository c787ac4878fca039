// The staging attempt of solve() (planner.cpp): staging.hpp's pieces around two calls of
// solve() itself, one per half.
#pragma once

#include <chrono>

#include "tracs/edge_scheduler.hpp"
#include "tracs/planner.hpp"
#include "tracs/staging.hpp"

namespace tracs {

// A stay plan by way of `holding` (holding_cells() of the graph) and `assigned`
// (assign_holding() of them; empty when they cannot take the robots): kSolved with the joined
// plan, else the reason (and no paths). `clock_start` and options.time_limit_s give the
// deadline both halves share. When solved, `first_half` (may be null) gets the first half
// (start -> holding cell) for the improvement phase.
ScheduleResult stage_and_plan(const RoutingGraph& graph, const Instance& inst,
                              const std::vector<Cell>& holding, const std::vector<Cell>& assigned,
                              const PlanOptions& options, std::chrono::steady_clock::time_point clock_start,
                              const Termination& stop, StagingReport& report,
                              std::vector<std::vector<Cell>>* first_half = nullptr);

}  // namespace tracs
