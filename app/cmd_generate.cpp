// `tracs generate warehouse` and `tracs generate scen`: MovingAI maps from warehouse layout
// parameters or presets, and seeded random scens for any map.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/rough_layout.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs::cli {

namespace {

struct WarehouseArgs {
  std::string preset;
  std::string out;
  // Each set option overrides the preset's (or the default layout's) value.
  std::optional<int> shelf_length, shelf_depth, aisle_width, cross_aisle_width, block_rows, block_cols,
      border, workstation_left, workstation_right, workstation_width;
  bool no_wall = false;
  std::optional<std::uint64_t> roughen;  // seed of the roughening (rough_layout.hpp)
};

int run_generate_warehouse(const WarehouseArgs& a) {
  WarehouseLayout l;
  if (!a.preset.empty()) {
    try {
      l = warehouse_preset(a.preset);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: " << e.what() << '\n';
      return kExitBadInput;
    }
  }
  auto set = [](int& field, const std::optional<int>& v) {
    if (v) field = *v;
  };
  set(l.shelf_length, a.shelf_length);
  set(l.shelf_depth, a.shelf_depth);
  set(l.aisle_width, a.aisle_width);
  set(l.cross_aisle_width, a.cross_aisle_width);
  set(l.block_rows, a.block_rows);
  set(l.block_cols, a.block_cols);
  set(l.border, a.border);
  set(l.workstation_left, a.workstation_width);
  set(l.workstation_right, a.workstation_width);
  set(l.workstation_left, a.workstation_left);
  set(l.workstation_right, a.workstation_right);
  if (a.no_wall) l.wall = false;
  Grid grid;
  try {
    grid = generate_warehouse(l);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (a.roughen) grid = roughen(grid, *a.roughen);
  write_file_atomic(a.out, [&](std::ostream& os) { write_map(os, grid); });
  const Components comp = connected_components(grid);
  std::cout << fmt::format("wrote {}: height {} x width {}, {} free cells, {} free region{}\n", a.out,
                           grid.height(), grid.width(), grid.free_count(), comp.size.size(),
                           comp.size.size() == 1 ? "" : "s");
  return kExitOk;
}

struct ScenArgs {
  std::string map;
  std::size_t n = 0;
  std::uint64_t seed = 0;
  std::string out;
};

int run_generate_scen(const ScenArgs& a) {
  const Grid grid = read_map(a.map);
  Instance inst;
  try {
    inst = random_instance(grid, a.n, a.seed);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << a.map << ": " << e.what() << '\n';
    return kExitBadInput;
  }
  const auto rows = scen_rows(grid, inst, std::filesystem::path(a.map).filename().string());
  write_file_atomic(a.out, [&](std::ostream& os) { write_scen(os, rows); });
  std::cout << fmt::format("wrote {}: {} robots on {} (seed {})\n", a.out, a.n, a.map, a.seed);
  return kExitOk;
}

void add_warehouse(CLI::App& gen, Runner& run) {
  auto a = std::make_shared<WarehouseArgs>();
  std::string names;
  for (const auto& n : warehouse_preset_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App* cmd = gen.add_subcommand(
      "warehouse", "Write a MovingAI .map of a warehouse from a preset and/or layout parameters");
  const WarehouseLayout d;  // defaults without --preset
  cmd->add_option("--preset", a->preset, "preset (height x width): " + names);
  cmd->add_option("-o,--output", a->out, "output .map file")->required();
  cmd->add_option("--shelf-length", a->shelf_length,
                  fmt::format("{} (default {})", "cells of a shelf block along its aisle", d.shelf_length));
  cmd->add_option("--shelf-depth", a->shelf_depth,
                  fmt::format("{} (default {})", "rows of a shelf block", d.shelf_depth));
  cmd->add_option("--aisle-width", a->aisle_width,
                  fmt::format("{} (default {})", "free rows between shelf blocks", d.aisle_width));
  cmd->add_option("--cross-aisle-width", a->cross_aisle_width,
                  fmt::format("{} (default {})", "free columns between shelf blocks", d.cross_aisle_width));
  cmd->add_option("--block-rows", a->block_rows,
                  fmt::format("{} (default {})", "shelf blocks top to bottom", d.block_rows));
  cmd->add_option("--block-cols", a->block_cols,
                  fmt::format("{} (default {})", "shelf blocks left to right", d.block_cols));
  cmd->add_option("--border", a->border,
                  fmt::format("{} (default {})", "free corridor around the shelf area", d.border));
  cmd->add_option("--workstation-width", a->workstation_width,
                  fmt::format("{} (default {})", "open area at each side", d.workstation_left));
  cmd->add_option("--workstation-left", a->workstation_left,
                  fmt::format("{} (default {})", "open area at the left", d.workstation_left));
  cmd->add_option("--workstation-right", a->workstation_right,
                  fmt::format("{} (default {})", "open area at the right", d.workstation_right));
  cmd->add_flag("--no-wall", a->no_wall, "no ring of blocked cells around the map");
  cmd->add_option("--roughen", a->roughen,
                  "irregular layout from this seed: shelf blocks removed or grown, pillars that make "
                  "dead ends (as bench stress --irregular)")
      ->check(unsigned_integer());
  cmd->callback([a, &run] { run = [a] { return run_generate_warehouse(*a); }; });
}

void add_scen(CLI::App& gen, Runner& run) {
  auto a = std::make_shared<ScenArgs>();
  CLI::App* cmd = gen.add_subcommand(
      "scen", "Write a random MovingAI .scen: distinct free starts and goals in the largest region");
  cmd->add_option("--map", a->map, "MovingAI .map file")->required();
  cmd->add_option("-n,--agents", a->n, "number of robots")
      ->required()
      ->check(unsigned_integer())
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "random seed (same seed, same scen)")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_option("-o,--output", a->out, "output .scen file")->required();
  cmd->callback([a, &run] { run = [a] { return run_generate_scen(*a); }; });
}

}  // namespace

void add_generate_commands(CLI::App& app, Runner& run) {
  CLI::App* gen = app.add_subcommand("generate", "Generate warehouse maps and random scens");
  gen->require_subcommand(1);
  add_warehouse(*gen, run);
  add_scen(*gen, run);
}

}  // namespace tracs::cli
