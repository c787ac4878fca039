// Routing time of HybridRouter after graph construction (issue 3 target: 1000 robots on
// warehouse-10-20-10-2-1 in <= 5 ms on one thread) and the cost of its prepare step.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "../tests/toy_orientation.hpp"
#include "tracs/hybrid_router.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"

namespace {

struct Fixture {
  tracs::RoutingGraph graph;
  tracs::Instance instance;
};

const Fixture* warehouse_fixture() {
  static const Fixture* f = []() -> const Fixture* {
    const std::filesystem::path dir = TRACS_MOVINGAI_DIR;
    const auto map = dir / "warehouse-10-20-10-2-1.map";
    const auto scen = dir / "warehouse-10-20-10-2-1-random-1.scen";
    if (!std::filesystem::exists(map) || !std::filesystem::exists(scen)) return nullptr;
    const tracs::Grid grid = tracs::read_map(map);
    auto* out = new Fixture{tracs::test::toy_oriented_graph(grid), {}};
    out->instance = tracs::make_instance(grid, tracs::read_scen(scen), 1000);
    return out;
  }();
  return f;
}

// Args: threads, table (1: prepared junction table, 0: A* + lazy cache), cold (1: a fresh
// router, hence an empty cache, per iteration; its construction is not timed).
void BM_RouteAll1000Warehouse(benchmark::State& state) {
  const Fixture* f = warehouse_fixture();
  if (!f) {
    state.SkipWithError("../shared/benchmarks/movingai not found");
    return;
  }
  const tracs::RouterOptions opt{.threads = static_cast<int>(state.range(0)),
                                 .use_table = state.range(1) != 0};
  auto router = std::make_unique<tracs::HybridRouter>(f->graph, opt);
  tracs::RouterStats total;
  for (auto _ : state) {
    if (state.range(2) != 0) {
      state.PauseTiming();
      router = std::make_unique<tracs::HybridRouter>(f->graph, opt);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(router->route_all(f->instance.starts, f->instance.goals));
    if (state.range(2) != 0) {
      const auto st = router->stats();
      total.expansions += st.expansions;
      total.cache_hits += st.cache_hits;
      total.cache_misses += st.cache_misses;
    }
  }
  if (state.range(2) == 0) total = router->stats();
  state.counters["prepare_ms"] = router->prepare_ms();
  state.counters["expansions/robot"] =
      static_cast<double>(total.expansions) / (1000.0 * static_cast<double>(state.iterations()));
  const double queries = static_cast<double>(total.cache_hits + total.cache_misses);
  if (queries > 0) state.counters["cache_hit_rate"] = static_cast<double>(total.cache_hits) / queries;
}
// Warm: one router reused (for table:0 its cache then holds every pair).
BENCHMARK(BM_RouteAll1000Warehouse)
    ->ArgsProduct({{1, 2}, {1, 0}, {0}})
    ->ArgNames({"threads", "table", "cold"})
    ->Unit(benchmark::kMillisecond);
// Cold: the first route_all after construction; a table build per iteration, so few of them.
BENCHMARK(BM_RouteAll1000Warehouse)
    ->ArgsProduct({{1}, {1, 0}, {1}})
    ->ArgNames({"threads", "table", "cold"})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

void BM_PrepareWarehouse(benchmark::State& state) {
  const Fixture* f = warehouse_fixture();
  if (!f) {
    state.SkipWithError("../shared/benchmarks/movingai not found");
    return;
  }
  for (auto _ : state) {
    tracs::HybridRouter router(f->graph, {.threads = static_cast<int>(state.range(0))});
    benchmark::DoNotOptimize(router.has_table());
  }
  state.counters["junctions"] = static_cast<double>(f->graph.junctions().size());
}
BENCHMARK(BM_PrepareWarehouse)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
