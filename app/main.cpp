// `tracs`: plan, validate and benchmark warehouse robot fleets (see README.md).
#include <fmt/format.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "cli_common.hpp"
#include "tracs/input_error.hpp"

namespace {

// The heap of a planning run. A plan allocates and frees grid-sized arrays and whole path sets
// many times over, and on a virtual machine each first touch of a 4 KiB page is a costly fault.
// So freed memory stays in the heap (glibc would hand blocks above 128 KiB back to the kernel,
// and every new one would fault afresh), the heap grows 64 MiB at a time, and that region asks
// for transparent huge pages: one fault per 2 MiB. On this machine (10-20 random-1 N = 1000
// `stay`) planning took 51-62 ms before, 44-46 ms keeping freed memory, 32-38 ms with huge
// pages too. Where the kernel offers no huge pages the madvise call is refused and harmless.
void tune_heap() {
#if defined(__GLIBC__) && defined(__linux__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  void* block = std::malloc(1 << 20);  // larger than the start-up heap: the heap grows now
  if (block == nullptr) return;
  constexpr std::uintptr_t kHuge = 2u << 20;
  const auto from = (reinterpret_cast<std::uintptr_t>(block) + kHuge - 1) & ~(kHuge - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (end > from) madvise(reinterpret_cast<void*>(from), end - from, MADV_HUGEPAGE);
  std::free(block);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  tune_heap();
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
