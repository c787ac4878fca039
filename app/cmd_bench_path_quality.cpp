// `tracs bench path-quality (--map M | --preset NAME)`: route / shortest-path ratios of
// HybridRouter per distance bucket (SPEC §2 and §5, paper sec. III "Path Quality"):
// pairs.csv, summary.csv, summary.md and path_quality.png in the output directory.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "cli_common.hpp"
#include "plot_runner.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/map_io.hpp"
#include "tracs/path_quality.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs::cli {

namespace {

struct PathQualityArgs {
  std::string map;
  std::string preset;
  std::string out;
  int pairs = 200;
  std::uint64_t seed = 1;
  RouterOptions router;
};

struct Timings {
  double graph_ms = 0.0;
  double prepare_ms = 0.0;
  double route_ms = 0.0;
  bool table = false;  // graph legs came from the junction table
};

void write_pairs_csv(const std::filesystem::path& file, const Grid& grid, const PathQualityReport& report) {
  write_file_atomic(file, [&](std::ostream& out) {
    out << "start_x,start_y,goal_x,goal_y,bfs_distance,route_length,ratio,bucket\n";
    for (const PathQualityPair& p : report.pairs) {
      const Point s = grid.point(p.start);
      const Point g = grid.point(p.goal);
      const std::string ratio = p.route_length < 0 ? "nan" : fmt::format("{:.6f}", p.ratio);
      out << fmt::format("{},{},{},{},{},{},{},{}\n", s.x, s.y, g.x, g.y, p.bfs_distance, p.route_length,
                         ratio, kPathQualityBuckets[p.bucket].name);
    }
  });
}

void write_summary_csv(const std::filesystem::path& file, const PathQualityReport& report) {
  write_file_atomic(file, [&](std::ostream& out) {
    out << "bucket,count,mean,median,p5,p95\n";
    for (const BucketSummary& b : report.buckets) {
      out << fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", b.bucket, b.count, b.mean, b.median, b.p5,
                         b.p95);
    }
  });
}

std::string summary_table(const PathQualityReport& report) {
  std::string t = "| bucket | count | mean | median | p5 | p95 |\n|---|---:|---:|---:|---:|---:|\n";
  for (const BucketSummary& b : report.buckets) {
    t += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} |\n", b.bucket, b.count, b.mean, b.median,
                     b.p5, b.p95);
  }
  return t;
}

void write_summary_md(const std::filesystem::path& file, const std::string& source, const PathQualityArgs& a,
                      const PathQualityReport& report, const Timings& t, const RouterStats& st,
                      std::size_t unroutable) {
  write_file_atomic(file, [&](std::ostream& out) {
    out << "# Path quality: " << source << "\n\n";
    out << "Route moves / shortest 4-connected grid distance (BFS, undirected), per distance "
           "bucket.\n\n";
    out << summary_table(report) << '\n';
    out << fmt::format("- pairs per bucket asked: {}, seed {}, k = {}, radius = {}\n", a.pairs, a.seed,
                       a.router.k, a.router.radius);
    out << fmt::format(
        "- graph build {:.1f} ms, router prepare {:.1f} ms, routing all pairs "
        "{:.2f} ms ({} thread(s))\n",
        t.graph_ms, t.prepare_ms, t.route_ms, a.router.threads);
    const std::uint64_t queries = st.cache_hits + st.cache_misses;
    out << fmt::format(
        "- graph legs from {}; search expansions {}, table lookups {}, cache hits "
        "{}, misses {} (hit rate {})\n",
        t.table ? "the prepared junction table" : "A* + (entry, exit) cache", st.expansions, st.table_lookups,
        st.cache_hits, st.cache_misses,
        queries ? fmt::format("{:.1f}%",
                              100.0 * static_cast<double>(st.cache_hits) / static_cast<double>(queries))
                : std::string("n/a"));
    if (unroutable > 0) out << fmt::format("- **{} pairs could not be routed**\n", unroutable);
  });
}

int run_path_quality(const PathQualityArgs& a) {
  const Grid grid = a.map.empty() ? generate_warehouse(warehouse_preset(a.preset)) : read_map(a.map);
  const std::string source =
      a.map.empty() ? "preset " + a.preset : std::filesystem::path(a.map).filename().string();
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  Timings t;
  auto t0 = Clock::now();
  const BuiltGraph built = build_routing_graph(grid);
  t.graph_ms = ms_since(t0);
  HybridRouter router(built.graph, a.router);
  t.prepare_ms = router.prepare_ms();
  t.table = router.has_table();
  auto pairs = sample_path_quality_pairs(grid, {.pairs_per_bucket = a.pairs, .seed = a.seed});
  t0 = Clock::now();
  const PathQualityReport report = measure_path_quality(router, std::move(pairs));
  t.route_ms = ms_since(t0);
  std::size_t unroutable = 0;
  for (const BucketSummary& b : report.buckets) unroutable += b.unroutable;

  const std::filesystem::path out = a.out;
  std::filesystem::create_directories(out);
  write_pairs_csv(out / "pairs.csv", grid, report);
  write_summary_csv(out / "summary.csv", report);
  write_summary_md(out / "summary.md", source, a, report, t, router.stats(), unroutable);
  run_plot_script("path_quality.py", {(out / "pairs.csv").string(), (out / "path_quality.png").string(),
                                      "Path quality: " + source});
  fmt::print("path quality on {} ({} pairs, seed {}, k={}, radius={})\n", source, report.pairs.size(), a.seed,
             a.router.k, a.router.radius);
  fmt::print("{}", summary_table(report));
  fmt::print("graph build {:.1f} ms, prepare {:.1f} ms, routing {:.2f} ms; results in {}\n", t.graph_ms,
             t.prepare_ms, t.route_ms, out.string());
  if (unroutable > 0) {
    fmt::print(stderr, "error: {} sampled pairs could not be routed on the directed graph\n", unroutable);
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

void add_path_quality_bench(CLI::App& bench, Runner& run) {
  auto args = std::make_shared<PathQualityArgs>();
  CLI::App* cmd =
      bench.add_subcommand("path-quality", "Route length over shortest grid distance, per distance bucket");
  auto* map = cmd->add_option("--map", args->map, "MovingAI .map file")->check(CLI::ExistingFile);
  std::string presets;
  for (const auto& n : warehouse_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  auto* preset =
      cmd->add_option("--preset", args->preset, "Generated warehouse instead of a map file: " + presets);
  map->excludes(preset);
  cmd->add_option("--pairs", args->pairs, "Start-goal pairs per distance bucket")
      ->capture_default_str()
      ->check(CLI::Range(1, 1'000'000));
  cmd->add_option("--seed", args->seed, "Seed of the pair sampling")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_option("-k", args->router.k, "Entry / exit candidates per robot")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--radius", args->router.radius, "Local search radius (moves)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1'000'000));
  cmd->add_flag("!--no-table", args->router.use_table,
                "Graph legs by A* with the (entry, exit) cache, not the prepared junction table");
  cmd->add_option("--threads", args->router.threads, "Routing threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->callback([args, &run] {
    if (args->map.empty() && args->preset.empty()) throw CLI::RequiredError("--map or --preset");
    run = [args] { return run_path_quality(*args); };
  });
}

}  // namespace tracs::cli
