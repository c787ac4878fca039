// validate_solution() on the size the brief asks for: ~20,000 robots x 2,000 steps. Every
// robot turns around its own 2x2 block (rotations of four are valid), so the whole plan is
// checked without an early exit.
#include <benchmark/benchmark.h>

#include <vector>

#include "tracs/validator.hpp"

namespace {

void BM_ValidateRotatingBlocks(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));  // grid side, even
  const int steps = static_cast<int>(state.range(1));
  const tracs::Grid grid(side, side, std::vector<std::uint8_t>(static_cast<std::size_t>(side) * side, 1));
  tracs::Solution sol;
  tracs::Instance inst;
  const int dx[4] = {0, 1, 1, 0};  // clockwise corners of a block
  const int dy[4] = {0, 0, 1, 1};
  for (int by = 0; by < side; by += 2) {
    for (int bx = 0; bx < side; bx += 2) {
      for (int k = 0; k < 4; ++k) {
        std::vector<tracs::Cell> path(static_cast<std::size_t>(steps));
        for (int t = 0; t < steps; ++t) {
          const int corner = (k + t) % 4;
          path[static_cast<std::size_t>(t)] = grid.cell({bx + dx[corner], by + dy[corner]});
        }
        inst.starts.push_back(path.front());
        inst.goals.push_back(path.back());
        sol.paths.push_back(std::move(path));
      }
    }
  }
  for (auto _ : state) {
    const auto report = tracs::validate_solution(grid, inst, sol);
    if (!report.valid) state.SkipWithError("rotation plan reported invalid");
    benchmark::DoNotOptimize(report.soc);
  }
  state.counters["robots"] = static_cast<double>(inst.size());
  state.counters["robot_steps"] = benchmark::Counter(
      static_cast<double>(inst.size()) * steps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ValidateRotatingBlocks)->Args({142, 2000})->Unit(benchmark::kMillisecond);

}  // namespace
