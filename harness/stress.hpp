// The stress runner (issue 6): many small random warehouses and fleets through plan + the
// independent validator, each run in a forked child with a kill deadline. A run must end in a
// valid plan or an honest "not solved" with a collision-free partial plan; an invalid plan, a
// crash or a hang is a failure. Unsolved runs are allowed (stay is not complete yet) and are
// listed by seed: `tracs bench stress --count 1 --seed SEED` repeats exactly that run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tracs/planner.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs::harness {

// One random instance; everything follows from its seed.
struct StressCase {
  std::uint64_t seed = 0;
  WarehouseLayout layout;
  bool irregular = false;  // the warehouse roughened (stress_grid)
  std::size_t n = 0;       // 1 .. max_density x free cells
  PlanOptions options;     // variant, rho, headway, k drawn at random; reorder on odd seeds,
                           // improve on every third
};
// Layout: shelves 2-12 x 1-3, aisles and cross aisles 1-3, 1-8 x 1-6 blocks, border 0-2,
// workstations 0-6 per side, wall or not; rho in [0.1, 1], headway 0-3, k 1-6, either variant;
// the reordering pass (PlanOptions::reorder) on odd seeds and the improvement phase
// (PlanOptions::improve, 50 neighbourhoods: deterministic) on seeds = 2 mod 3, with two
// searchers in parallel rounds on seeds = 5 mod 6. The CSV's `improve` column has the number
// of searchers (0: no phase).
// With `irregular`, the warehouse is roughened (tracs/rough_layout.hpp: shelf blocks removed or
// grown, pillars that make dead ends), from the same seed; the other draws are as without.
StressCase stress_case(std::uint64_t seed, double max_density = 0.3, bool irregular = false);

// The case's map: its warehouse, roughened when the case is irregular.
Grid stress_grid(const StressCase& c);

struct StressOptions {
  std::filesystem::path out_dir;  // stress.csv, summary.md, failures/
  std::size_t count = 10000;
  std::uint64_t seed = 1;      // run i uses seed + i
  double time_limit_s = 10.0;  // per run; the child is killed at kill_after_s(limit)
  double max_density = 0.3;
  bool irregular = false;       // roughened warehouses (stress_case)
  bool keep_instances = false;  // every run's map and scen under DIR/instances/
  bool progress = true;         // a progress line on stderr
  std::string command_line;     // recorded in summary.md
};

// outcome per run: solved | unsolved (collision-free, some robots off their goals, or the
// planner stopped with a reason) | invalid (the validator rejected a plan in a way other than
// missing goals, or the planner claimed solved for a plan the validator rejects) | crashed |
// hung (killed at the deadline) | error (no fork).
struct StressSummary {
  std::size_t runs = 0, solved = 0, unsolved = 0, invalid = 0, crashed = 0, hung = 0, errors = 0;
  std::vector<std::uint64_t> unsolved_seeds;
  std::vector<std::uint64_t> failed_seeds;  // invalid, crashed, hung, error
  bool clean() const { return invalid == 0 && crashed == 0 && hung == 0 && errors == 0; }
};

// Runs them all; writes DIR/stress.csv (one row per run), DIR/summary.md, and for every failed
// run its map and scen under DIR/failures/. The caller must be single-threaded (fork).
StressSummary run_stress(const StressOptions& options);

}  // namespace tracs::harness
