// Micro-benchmarks of the grid primitives the planners lean on.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"

namespace {

void BM_BfsWarehouse(benchmark::State& state) {
  const std::filesystem::path map = TRACS_MOVINGAI_DIR "/warehouse-10-20-10-2-1.map";
  if (!std::filesystem::exists(map)) {
    state.SkipWithError("../shared/benchmarks/movingai not found");
    return;
  }
  const tracs::Grid grid = tracs::read_map(map);
  tracs::Cell source = 0;
  while (!grid.is_free(source)) ++source;
  for (auto _ : state) benchmark::DoNotOptimize(tracs::bfs_distances(grid, source));
}
BENCHMARK(BM_BfsWarehouse)->Unit(benchmark::kMicrosecond);

}  // namespace
