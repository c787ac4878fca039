// `tracs bench stress`: random warehouses and fleets through plan + the independent validator
// (harness/stress.hpp). Exit 0 when no run produced an invalid plan, crashed or hung (unsolved
// runs are counted and listed, not failures), 1 otherwise.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "harness/stress.hpp"

namespace tracs::cli {

void add_stress_bench(CLI::App& bench, Runner& run) {
  auto o = std::make_shared<harness::StressOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = bench.add_subcommand(
      "stress", "Random warehouses x fleets x parameters through plan + validate (issue 6)");
  cmd->add_option("--out", *out, "Output folder (stress.csv, summary.md, failures/)")->required();
  cmd->add_option("--count", o->count, "Runs")
      ->check(unsigned_integer())
      ->check(CLI::Range(1, 100'000'000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the first run; run i uses seed + i")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "Per-run planner time limit, seconds")
      ->check(finite_number())
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--max-density", o->max_density, "Largest N as a share of the free cells")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--irregular", o->irregular,
                "Roughen each warehouse: shelf blocks removed or grown, pillars that make dead ends");
  cmd->add_flag("--keep-instances", o->keep_instances,
                "Write every run's map and scen to OUT/instances/ (not only the unsolved and failed "
                "ones), to replay any run with tracs plan");
  cmd->callback([&run, o, out] {
    run = [o, out] {
      o->out_dir = *out;
      o->command_line = fmt::format(
          "tracs bench stress --count {} --seed {} --time-limit {} "
          "--max-density {}{}{} --out {}",
          o->count, o->seed, o->time_limit_s, o->max_density, o->irregular ? " --irregular" : "",
          o->keep_instances ? " --keep-instances" : "", *out);
      const harness::StressSummary s = harness::run_stress(*o);
      std::cout << fmt::format(
          "stress: {} runs: solved {} unsolved {} invalid {} crashed {} hung {} error {} "
          "(details in {}/summary.md)\n",
          s.runs, s.solved, s.unsolved, s.invalid, s.crashed, s.hung, s.errors, *out);
      return s.clean() ? kExitOk : kExitFailed;
    };
  });
}

}  // namespace tracs::cli
