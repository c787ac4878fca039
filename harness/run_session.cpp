#include "run_session.hpp"

#include <fmt/format.h>

#include <iostream>

namespace tracs::harness {

std::vector<std::string> csv_columns(const std::vector<std::string>& protocol_params) {
  std::vector<std::string> cols = record_columns();
  cols.insert(cols.end(), protocol_params.begin(), protocol_params.end());
  for (const auto& [k, v] : tracs_param_columns(TracsParams{})) cols.push_back(k);
  cols.push_back("command");
  return cols;
}

RunSession::RunSession(const std::filesystem::path& out_dir, std::vector<std::string> param_columns,
                       std::size_t planned_runs)
    : csv_path_((std::filesystem::create_directories(out_dir), out_dir / "runs.csv")),
      csv_(csv_path_, csv_columns(param_columns)),
      planned_(planned_runs),
      start_(std::chrono::steady_clock::now()) {}

RunResult RunSession::run(const Planner& planner, const BenchInstance& inst, Variant variant,
                          const RunSettings& settings, const std::function<void(RunRecord&)>& finish) {
  if (done_ >= planned_) planned_ = done_ + 1;
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  };
  std::cerr << fmt::format("[{}/{} {:.0f}s] {} {} {} {} n={} seed={} {} ...\n", done_ + 1, planned_,
                           elapsed(), settings.protocol, planner.name, inst.map_label, inst.scen_label,
                           inst.n, inst.seed, to_string(variant));
  RunResult res = run_planner(planner, inst, variant, settings);
  ++done_;
  if (finish) finish(res.record);
  csv_.append(record_fields(res.record, csv_.columns()));
  const RunRecord& r = res.record;
  std::cerr << fmt::format("    {} valid={} success={:.3f} planning={:.2f}s rss={:.0f}MB{}\n", r.status,
                           r.valid, r.success_rate, r.planning_ms / 1000.0, r.peak_rss_mb,
                           r.message.empty() ? "" : " (" + r.message + ")");
  return res;
}

}  // namespace tracs::harness
