// `tracs`: plan, validate and benchmark warehouse robot fleets (see README.md).
#include <fmt/format.h>

#include <exception>
#include <iostream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "cli_common.hpp"
#include "tracs/input_error.hpp"

namespace {

// A plan allocates and frees grid-sized arrays and whole path sets many times over. By default
// glibc hands blocks above 128 KiB back to the kernel on free, so every new one page-faults
// afresh; keeping them in the heap took 10-20 random-1 N = 1000 `stay` from 51-62 ms to
// 44-46 ms of planning (GLIBC_TUNABLES runs, 5 each). Peak memory is unchanged.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  using namespace tracs::cli;
  CLI::App app{"TRACS: traffic-aware routing and aisle coordination for warehouse robots"};
  app.set_version_flag("--version", "tracs 0.1.0");
  app.require_subcommand(1);
  Runner run;
  // Each subcommand file registers itself here (cli_common.hpp).
  add_graph_command(app, run);
  add_generate_commands(app, run);
  add_validate_command(app, run);
  add_plan_command(app, run);
  add_bench_commands(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return run ? run() : kExitBadInput;
  } catch (const tracs::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
}
