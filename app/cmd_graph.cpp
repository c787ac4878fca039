// `tracs graph --map M [--json F] [--png F]`: builds the directed routing graph (SPEC §3.1)
// and reports aisles, junctions, one-way / two-way cells, strong connectivity and repairs.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "graph_render.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/map_io.hpp"

namespace tracs::cli {

namespace {

struct GraphArgs {
  std::string map;
  std::string json;
  std::string png;
  int cell_px = 0;
  GraphOptions options;
};

nlohmann::json report_json(const std::string& map, const BuiltGraph& built) {
  const GraphReport& r = built.report;
  const Grid& grid = built.graph.grid();
  nlohmann::json j;
  j["map"] = map;
  j["width"] = grid.width();
  j["height"] = grid.height();
  j["free_cells"] = grid.free_count();
  j["strongly_connected"] = r.strongly_connected;
  j["components"] = r.components;
  j["free_components"] = r.free_components;
  j["lanes"] = r.lanes;
  j["aisles"] = r.aisles;
  j["junctions"] = r.junctions;
  j["edges"] = r.edges;
  j["one_way_cells"] = r.one_way_cells;
  j["two_way_cells"] = r.two_way_cells;
  j["isolated_cells"] = r.isolated_cells;
  j["open_area_cells"] = r.open_area_cells;
  j["segments"] = r.segments;
  j["bare_two_way_links"] = r.bare_two_way_links;
  j["corner_conflicts"] = r.corner_conflicts;
  j["bridge_links"] = r.bridge_links;
  j["flipped_lanes"] = r.flipped_lanes;
  j["two_way_repairs"] = r.two_way_repairs;
  nlohmann::json repaired = nlohmann::json::array();
  for (Cell c : r.repaired_cells) {
    const Point p = grid.point(c);
    repaired.push_back({p.x, p.y});
  }
  j["repaired_cells"] = std::move(repaired);
  j["build_ms"] = r.build_ms;
  nlohmann::json moves = nlohmann::json::array();
  static constexpr char kHex[] = "0123456789abcdef";
  for (int y = 0; y < grid.height(); ++y) {
    std::string row(static_cast<std::size_t>(grid.width()), '0');
    for (int x = 0; x < grid.width(); ++x) {
      row[static_cast<std::size_t>(x)] = kHex[built.graph.moves(grid.cell({x, y})) & 15];
    }
    moves.push_back(std::move(row));
  }
  j["moves"] = std::move(moves);
  return j;
}

void print_report(const std::string& map, const BuiltGraph& built) {
  const GraphReport& r = built.report;
  const Grid& grid = built.graph.grid();
  fmt::print("map                 {} ({}x{}, {} free cells)\n", map, grid.width(), grid.height(),
             grid.free_count());
  fmt::print("lanes               {}\n", r.lanes);
  fmt::print("aisles              {}\n", r.aisles);
  fmt::print("junctions           {}\n", r.junctions);
  fmt::print("edges               {}\n", r.edges);
  fmt::print("one-way cells       {}\n", r.one_way_cells);
  fmt::print("two-way cells       {} in {} segments ({} bridge links)\n", r.two_way_cells, r.segments,
             r.bridge_links);
  if (r.bare_two_way_links > 0) {
    fmt::print("bare two-way links  {} (two-way links outside any segment)\n", r.bare_two_way_links);
  }
  fmt::print("open-area cells     {}\n", r.open_area_cells);
  fmt::print("strong components   {} over {} free regions: {}\n", r.components, r.free_components,
             r.strongly_connected ? "strongly connected" : "NOT strongly connected");
  fmt::print(
      "repaired cells      {} ({} lanes reversed, {} pieces made two-way; {} corner "
      "conflicts)\n",
      r.repaired_cells.size(), r.flipped_lanes, r.two_way_repairs, r.corner_conflicts);
  fmt::print("build time          {:.2f} ms\n", r.build_ms);
}

}  // namespace

void add_graph_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<GraphArgs>();
  CLI::App* cmd = app.add_subcommand("graph", "Build the directed routing graph of a map and report it");
  cmd->add_option("--map", args->map, "MovingAI .map file")->required();
  cmd->add_option("--json", args->json, "Write the report and the per-cell move mask as JSON");
  cmd->add_option("--png", args->png, "Draw the traffic policy as a PNG");
  cmd->add_option("--cell-px", args->cell_px, "Pixels per cell in the PNG (0: automatic)");
  cmd->add_option("--max-aisle-lanes", args->options.max_aisle_lanes,
                  "Corridors at most this wide are aisles")
      ->capture_default_str();
  cmd->add_flag("!--no-repair", args->options.repair, "Report connectivity without repairing it");
  cmd->callback([args, &run] {
    run = [args] {
      const Grid grid = read_map(args->map);
      const BuiltGraph built = build_routing_graph(grid, args->options);
      print_report(args->map, built);
      if (!args->json.empty()) {
        const nlohmann::json j = report_json(args->map, built);
        write_file_atomic(args->json, [&](std::ostream& out) { out << j.dump(1) << '\n'; });
      }
      if (!args->png.empty()) render_graph_png(built, args->png, {args->cell_px});
      return built.report.strongly_connected ? kExitOk : kExitFailed;
    };
  });
}

}  // namespace tracs::cli
