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
void add_bench_commands(CLI::App& app, Runner& run);
// The protocols under `bench` (cmd_bench_protocols.cpp); called by add_bench_commands.
void add_bench_protocol_commands(CLI::App& bench, Runner& run);

}  // namespace tracs::cli
