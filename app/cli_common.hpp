// Shared pieces of the `tracs` subcommands: each registers itself on the root App and leaves
// a runner behind that returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace tracs::cli {

using Runner = std::function<int()>;

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // ran, but the answer is "no" (invalid, unsolved)
inline constexpr int kExitBadInput = 2;  // unreadable or malformed input

void add_generate_commands(CLI::App& app, Runner& run);
void add_validate_command(CLI::App& app, Runner& run);
void add_graph_command(CLI::App& app, Runner& run);
void add_plan_command(CLI::App& app, Runner& run);
// `tracs bench`: the parent of the benchmark protocols (SPEC §5), each added by one function.
void add_bench_commands(CLI::App& app, Runner& run);
void add_path_quality_bench(CLI::App& bench, Runner& run);
// fixed-scene, budget, traffic, movingai (cmd_bench_protocols.cpp).
void add_bench_protocol_commands(CLI::App& bench, Runner& run);

}  // namespace tracs::cli
