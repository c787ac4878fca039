// Shared pieces of the `tracs` subcommands: each registers itself on the root App and leaves
// a runner behind that returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>

namespace tracs::cli {

using Runner = std::function<int()>;

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // ran, but the answer is "no" (invalid, unsolved)
inline constexpr int kExitBadInput = 2;  // unreadable or malformed input

// Checks on an option's text, before CLI11 converts it: its own leave holes (NaN passes a
// Range; for unsigned options "-1" wraps and too many digits saturate silently).
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
          return "expected a whole number from 0 to 18446744073709551615, got '" + s + "'";
        }
        return {};
      },
      "UINT");
}
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
          return "expected a finite number, got '" + s + "'";
        }
        return {};
      },
      "FINITE");
}

void add_generate_commands(CLI::App& app, Runner& run);
void add_validate_command(CLI::App& app, Runner& run);
void add_graph_command(CLI::App& app, Runner& run);
void add_plan_command(CLI::App& app, Runner& run);
// `tracs bench`: the parent of the benchmark protocols (SPEC §5), each added by one function.
void add_bench_commands(CLI::App& app, Runner& run);
void add_path_quality_bench(CLI::App& bench, Runner& run);
// fixed-scene, budget, traffic, movingai (cmd_bench_protocols.cpp).
void add_bench_protocol_commands(CLI::App& bench, Runner& run);
// stress: random instances through plan + validate (cmd_bench_stress.cpp).
void add_stress_bench(CLI::App& bench, Runner& run);

}  // namespace tracs::cli
