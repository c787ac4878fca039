// The instances the protocols run: a grid, its robots, and the map/scen files a peer planner
// reads ({map}, {scen}). Seeded instances are written to DIR/instances/ so every planner gets
// the identical start-goal assignment.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"

namespace tracs::harness {

struct BenchInstance {
  std::string map_label;   // e.g. "81x125" or "warehouse-10-20-10-2-1"
  std::string scen_label;  // "random" (seeded) or the scen file stem
  const Grid* grid = nullptr;
  std::filesystem::path map_file;
  std::filesystem::path scen_file;
  Instance robots;
  std::size_t n = 0;
  std::uint64_t seed = 0;
  std::int64_t lower_bound = 0;  // flowtime lower bound (sum of BFS distances)
};

// Writes DIR/instances/<label>.map once per label (callers share one grid per label).
std::filesystem::path write_instance_map(const Grid& grid, const std::string& label,
                                         const std::filesystem::path& dir);

// random_instance(grid, n, seed), written as DIR/instances/<label>-n<n>-s<seed>.scen.
BenchInstance seeded_instance(const Grid& grid, const std::string& label,
                              const std::filesystem::path& map_file, std::size_t n, std::uint64_t seed,
                              const std::filesystem::path& dir);

// The first n rows of an existing scen (MovingAI); peers read the same files.
BenchInstance scen_instance(const Grid& grid, const std::filesystem::path& map_file,
                            const std::filesystem::path& scen_file, std::size_t n);

}  // namespace tracs::harness
