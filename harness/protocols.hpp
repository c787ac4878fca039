// The benchmark protocols of the paper's section III (SPEC §5). Each writes DIR/runs.csv,
// DIR/summary.md and PNG figures, and returns the CLI exit code (0: every TRACS run solved,
// 1: some TRACS run did not, peers never change the exit code).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "peer_command.hpp"
#include "tracs/solution.hpp"
#include "tracs_child.hpp"

namespace tracs::harness {

struct CommonOptions {
  std::filesystem::path out_dir;
  std::vector<PeerSpec> peers;
  bool run_tracs = true;
  double time_limit_s = 600.0;
  bool keep_plans = false;
  // Draws a figure: runs scripts/plots/<script> with args (the CLI passes run_plot_script);
  // empty: no figures.
  std::function<bool(const std::string&, const std::vector<std::string>&)> draw;
  TracsParams tracs;
  std::string command_line;  // recorded in summary.md
};

// The map: a generated preset ("81x125", "207x457", "307x927") or a .map file.
struct MapChoice {
  std::string preset;
  std::filesystem::path map_file;
};

struct FixedSceneOptions {
  CommonOptions common;
  MapChoice map{"81x125", {}};
  std::vector<std::size_t> ns;  // default 100..1000 by 100
  int seeds = 3;                // seeds 1..seeds
  std::vector<Variant> variants{Variant::kStay};
};
int run_fixed_scene(const FixedSceneOptions& o);

struct BudgetOptions {
  CommonOptions common;  // time_limit_s is the budget
  MapChoice map{"207x457", {}};
  std::size_t start = 10;
  std::size_t max_n = 0;  // 0: until the free cells run out
  std::uint64_t seed = 1;
  Variant variant = Variant::kStay;
};
int run_budget(const BudgetOptions& o);

struct TrafficOptions {
  CommonOptions common;
  MapChoice map{"81x125", {}};
  std::size_t n = 500;
  std::uint64_t seed = 1;
  Variant variant = Variant::kStay;
};
int run_traffic(const TrafficOptions& o);

struct MovingaiOptions {
  CommonOptions common;
  std::filesystem::path map_file;
  std::vector<std::filesystem::path> scens;
  std::vector<std::size_t> ns;
};
int run_movingai(const MovingaiOptions& o);

}  // namespace tracs::harness
