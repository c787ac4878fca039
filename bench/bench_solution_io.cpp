// Writing and reading the lacam3 text format at fleet scale (20,164 robots x 200 steps,
// about 40 MB of text), the sizes `tracs validate` sees from large peers' runs.
#include <benchmark/benchmark.h>

#include <sstream>
#include <vector>

#include "rotating_plan.hpp"
#include "tracs/solution_io.hpp"

namespace {

void BM_SolutionTextWriteRead(benchmark::State& state) {
  const auto p = tracs::bench::rotating_plan(142, static_cast<int>(state.range(0)));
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
