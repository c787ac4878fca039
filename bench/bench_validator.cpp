// validate_solution() on the size the brief asks for: ~20,000 robots x 2,000 steps. Every
// robot turns around its own 2x2 block (rotations of four are valid), so the whole plan is
// checked without an early exit.
#include <benchmark/benchmark.h>

#include <vector>

#include "rotating_plan.hpp"
#include "tracs/validator.hpp"

namespace {

void BM_ValidateRotatingBlocks(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));  // grid side, even
  const int steps = static_cast<int>(state.range(1));
  const auto [grid, inst, sol] = tracs::bench::rotating_plan(side, steps);
  for (auto _ : state) {
    const auto report = tracs::validate_solution(grid, inst, sol);
    if (!report.valid) state.SkipWithError("rotation plan reported invalid");
    benchmark::DoNotOptimize(report.soc);
  }
  state.counters["robots"] = static_cast<double>(inst.size());
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(inst.size()) * steps,
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ValidateRotatingBlocks)->Args({142, 2000})->Unit(benchmark::kMillisecond);

}  // namespace
