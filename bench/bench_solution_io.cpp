// Writing and reading the lacam3 text format at fleet scale (20,164 robots x 200 steps,
// about 40 MB of text), the sizes `tracs validate` sees from large peers' runs.
#include <benchmark/benchmark.h>

#include <sstream>
#include <vector>

#include "tracs/solution_io.hpp"

namespace {

struct Plan {
  tracs::Grid grid;
  tracs::Instance inst;
  tracs::Solution sol;
};

// Robots turning around their own 2x2 blocks, as in bench_validator.cpp.
Plan rotating_plan(int side, int steps) {
  Plan p{tracs::Grid(side, side, std::vector<std::uint8_t>(static_cast<std::size_t>(side) * side, 1)), {}, {}};
  const int dx[4] = {0, 1, 1, 0};
  const int dy[4] = {0, 0, 1, 1};
  for (int by = 0; by < side; by += 2) {
    for (int bx = 0; bx < side; bx += 2) {
      for (int k = 0; k < 4; ++k) {
        std::vector<tracs::Cell> path(static_cast<std::size_t>(steps));
        for (int t = 0; t < steps; ++t) {
          path[static_cast<std::size_t>(t)] = p.grid.cell({bx + dx[(k + t) % 4], by + dy[(k + t) % 4]});
        }
        p.inst.starts.push_back(path.front());
        p.inst.goals.push_back(path.back());
        p.sol.paths.push_back(std::move(path));
      }
    }
  }
  return p;
}

void BM_SolutionTextWriteRead(benchmark::State& state) {
  const Plan p = rotating_plan(142, static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::stringstream s;
    tracs::write_solution_text(s, p.grid, p.inst, p.sol, {});
    bytes = s.str().size();
    const tracs::SolutionFile f = tracs::parse_solution(s, "bench.txt", p.grid);
    if (f.solution.paths.size() != p.inst.size()) state.SkipWithError("robot count changed");
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_SolutionTextWriteRead)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
