// A protocol's run loop: runs.csv, the progress line on stderr, and the count of runs.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "csv_writer.hpp"
#include "planner_run.hpp"

namespace tracs::harness {

class RunSession {
 public:
  // Creates DIR and DIR/runs.csv with the fixed columns plus param_columns.
  RunSession(const std::filesystem::path& out_dir, std::vector<std::string> param_columns,
             std::size_t planned_runs);

  // Runs, prints progress, appends the row. planned_runs is a guide for the progress line
  // (budget searches stop early); it grows when more runs happen.
  // finish, when given, completes the record (protocol-specific columns) before it is written.
  RunResult run(const Planner& planner, const BenchInstance& inst, Variant variant,
                const RunSettings& settings, const std::function<void(RunRecord&)>& finish = {});

  std::size_t done() const { return done_; }
  const std::filesystem::path& csv_path() const { return csv_path_; }

 private:
  std::filesystem::path csv_path_;
  CsvWriter csv_;
  std::size_t planned_ = 0;
  std::size_t done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// record_columns() followed by the parameter keys (the TRACS parameters and "command" are
// always present).
std::vector<std::string> csv_columns(const std::vector<std::string>& protocol_params);

}  // namespace tracs::harness
