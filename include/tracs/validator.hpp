// The independent plan checker behind `tracs validate` (SPEC §4). It shares no code with any
// planner or scheduler: only the grid, the instance and the solution structures.
//
// A plan is valid when it has one path per robot, every step of every path is present, each
// path starts at the robot's start and ends at its goal, each step is a wait or a move to a
// 4-neighbour, every cell is free, no two robots share a cell at a step (vertex conflict) and
// no two robots exchange cells in one step (swap conflict). Following a robot into the cell it
// leaves, and rotations of three or more robots, are allowed.
//
// Occupancy: under stay a robot keeps its last cell after its path ends; under vanish it
// occupies nothing after its last step, and its path must end the step it first reaches its
// goal (SPEC §1: it leaves the floor then). Costs always use stay semantics, as lacam3 reports
// them: a robot's cost is the step after which it never leaves its goal; soc is their sum and
// makespan their maximum.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs {

enum class ViolationKind {
  kRobotCount,      // robot = paths in the plan, other = robots in the instance
  kMissingStep,     // robot has no cell at step (an empty path: step 0)
  kWrongStart,      // cell = where it starts, other_cell = its start
  kWrongGoal,       // step = its last step, cell = where it ends, other_cell = its goal
  kBadMove,         // from other_cell at step-1 to cell at step: neither a wait nor a 4-move
  kBlockedCell,     // cell is blocked (or outside the grid: then cell = {-1,-1})
  kVertexConflict,  // robots robot and other both on cell at step
  kSwapConflict,    // robot goes other_cell -> cell while other goes cell -> other_cell
  kPastGoal,        // vanish: robot is on its goal (cell) at step, before its path ends
};

std::string_view to_string(ViolationKind kind);

struct Violation {
  ViolationKind kind = ViolationKind::kRobotCount;
  int step = -1;  // -1 when not tied to a step
  int robot = -1;
  int other = -1;  // the second robot, -1 when none
  Point cell{-1, -1};
  Point other_cell{-1, -1};
  // One line, e.g. "vertex conflict at step 4: robots 2 and 7 both at (3,5)".
  std::string describe() const;
};

struct ValidationOptions {
  // Stop after this many violations (0: collect all of them).
  std::size_t max_violations = 10;
};

struct ValidationReport {
  bool valid = false;
  std::vector<Violation> violations;
  long long soc = 0;
  int makespan = 0;
};

// Checks every rule above for solution.variant. Runs in O(robots x steps) time with one
// stamp array over the cells; costs are computed even for invalid plans (robots without a
// path, or with paths off their goal, count their whole path).
ValidationReport validate_solution(const Grid& grid, const Instance& inst, const Solution& solution,
                                   const ValidationOptions& options = {});

}  // namespace tracs
