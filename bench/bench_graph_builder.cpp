// Build time of the directed routing graph (SPEC §3.1) on the MovingAI warehouse maps and the
// three generated presets.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "tracs/graph_builder.hpp"
#include "tracs/map_io.hpp"
#include "tracs/warehouse_generator.hpp"

namespace {

void build_graph(benchmark::State& state, const tracs::Grid& grid) {
  int two_way = 0;
  bool connected = true;
  for (auto _ : state) {
    const tracs::BuiltGraph built = tracs::build_routing_graph(grid);
    two_way = built.report.two_way_cells;
    connected = connected && built.report.strongly_connected;
    benchmark::DoNotOptimize(built.graph.junctions().data());
  }
  state.counters["free_cells"] = static_cast<double>(grid.free_count());
  state.counters["two_way_cells"] = two_way;
  state.counters["strongly_connected"] = connected ? 1 : 0;
}

void build_movingai(benchmark::State& state, const std::string& name) {
  const std::filesystem::path map = std::string(TRACS_MOVINGAI_DIR) + "/" + name;
  if (!std::filesystem::exists(map)) {
    state.SkipWithError("../shared/benchmarks/movingai not found");
    return;
  }
  build_graph(state, tracs::read_map(map));
}

void BM_BuildRoutingGraph_10_20(benchmark::State& state) {
  build_movingai(state, "warehouse-10-20-10-2-1.map");
}
void BM_BuildRoutingGraph_20_40(benchmark::State& state) {
  build_movingai(state, "warehouse-20-40-10-2-1.map");
}
void BM_BuildRoutingGraph_Preset(benchmark::State& state, const char* preset) {
  build_graph(state, tracs::generate_warehouse(tracs::warehouse_preset(preset)));
}
BENCHMARK(BM_BuildRoutingGraph_10_20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildRoutingGraph_20_40)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildRoutingGraph_Preset, 81x125, "81x125")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildRoutingGraph_Preset, 207x457, "207x457")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildRoutingGraph_Preset, 307x927, "307x927")->Unit(benchmark::kMillisecond);

}  // namespace
