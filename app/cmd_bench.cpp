// `tracs bench ...`: the benchmark protocols of SPEC §5. Each protocol lives in its own
// cmd_bench_*.cpp and registers itself on the `bench` subcommand here.
#include "cli_common.hpp"

namespace tracs::cli {

void add_bench_commands(CLI::App& app, Runner& run) {
  CLI::App* bench = app.add_subcommand("bench", "Run a benchmark protocol (SPEC §5)");
  bench->require_subcommand(1);
  add_path_quality_bench(*bench, run);
  add_bench_protocol_commands(*bench, run);
  add_stress_bench(*bench, run);
}

}  // namespace tracs::cli
