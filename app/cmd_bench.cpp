// `tracs bench ...`: the benchmark protocols of the paper's section III (SPEC §5).
#include "cli_common.hpp"

namespace tracs::cli {

void add_bench_commands(CLI::App& app, Runner& run) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmark protocols of the paper (SPEC §5)");
  bench->require_subcommand(1);
  add_bench_protocol_commands(*bench, run);
}

}  // namespace tracs::cli
