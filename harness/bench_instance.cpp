#include "bench_instance.hpp"

#include <fmt/format.h>

#include "plan_stats.hpp"
#include "tracs/atomic_file.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"

namespace tracs::harness {

std::filesystem::path write_instance_map(const Grid& grid, const std::string& label,
                                         const std::filesystem::path& dir) {
  const auto folder = dir / "instances";
  std::filesystem::create_directories(folder);
  const auto file = folder / (label + ".map");
  write_file_atomic(file, [&](std::ostream& out) { write_map(out, grid); });
  return file;
}

BenchInstance seeded_instance(const Grid& grid, const std::string& label,
                              const std::filesystem::path& map_file, std::size_t n, std::uint64_t seed,
                              const std::filesystem::path& dir) {
  BenchInstance b;
  b.map_label = label;
  b.scen_label = "random";
  b.grid = &grid;
  b.map_file = map_file;
  b.robots = random_instance(grid, n, seed);
  b.n = n;
  b.seed = seed;
  const auto rows = scen_rows(grid, b.robots, map_file.filename().string());
  for (const auto& r : rows) b.lower_bound += static_cast<std::int64_t>(r.optimal);
  const auto folder = dir / "instances";
  std::filesystem::create_directories(folder);
  b.scen_file = folder / fmt::format("{}-n{}-s{}.scen", label, n, seed);
  write_file_atomic(b.scen_file, [&](std::ostream& out) { write_scen(out, rows); });
  return b;
}

BenchInstance scen_instance(const Grid& grid, const std::filesystem::path& map_file,
                            const std::filesystem::path& scen_file, std::size_t n) {
  BenchInstance b;
  b.map_label = map_file.stem().string();
  b.scen_label = scen_file.stem().string();
  b.grid = &grid;
  b.map_file = map_file;
  b.scen_file = scen_file;
  b.robots = make_instance(grid, read_scen(scen_file), n);
  b.n = n;
  b.lower_bound = flowtime_lower_bound(grid, b.robots);
  return b;
}

}  // namespace tracs::harness
