// `tracs`: plan, validate and benchmark warehouse robot fleets (see README.md).
#include <fmt/format.h>

#include <exception>
#include <iostream>

#include "cli_common.hpp"
#include "tracs/input_error.hpp"

int main(int argc, char** argv) {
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
