// `tracs graph`: report, JSON (moves as hex rows equal to the library's mask), PNG, exit codes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tracs/graph_builder.hpp"
#include "tracs/map_io.hpp"

#ifdef TRACS_CLI

namespace tracs {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const int status = std::system((std::string(TRACS_CLI) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tracs_cmd_graph_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CmdGraph, JsonMatchesLibraryAndPngIsWritten) {
  const fs::path dir = temp_dir("ok");
  const std::string map = TRACS_TEST_DATA "/warehouse-10-20-10-2-1.map";
  ASSERT_EQ(run("graph --map " + map + " --json " + (dir / "g.json").string() + " --png " +
                (dir / "g.png").string()),
            0);
  std::ifstream in(dir / "g.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("strongly_connected").get<bool>());
  const Grid grid = read_map(map);
  const BuiltGraph built = build_routing_graph(grid);
  EXPECT_EQ(j.at("components").get<int>(), built.report.components);
  EXPECT_EQ(j.at("aisles").get<int>(), built.report.aisles);
  EXPECT_EQ(j.at("junctions").get<int>(), built.report.junctions);
  EXPECT_EQ(j.at("one_way_cells").get<int>(), built.report.one_way_cells);
  EXPECT_EQ(j.at("two_way_cells").get<int>(), built.report.two_way_cells);
  EXPECT_GE(j.at("build_ms").get<double>(), 0.0);
  const auto& moves = j.at("moves");
  ASSERT_EQ(moves.size(), static_cast<std::size_t>(grid.height()));
  for (int y = 0; y < grid.height(); ++y) {
    const std::string row = moves[static_cast<std::size_t>(y)].get<std::string>();
    ASSERT_EQ(row.size(), static_cast<std::size_t>(grid.width()));
    for (int x = 0; x < grid.width(); ++x) {
      const int bits = std::stoi(std::string(1, row[static_cast<std::size_t>(x)]), nullptr, 16);
      ASSERT_EQ(bits, built.graph.moves(grid.cell({x, y}))) << x << "," << y;
    }
  }
  std::ifstream png(dir / "g.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(CmdGraph, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = temp_dir("bad");
  std::ofstream(dir / "bad.map") << "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n";
  EXPECT_EQ(run("graph --map " + (dir / "bad.map").string() + " --json " + (dir / "g.json").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "g.json"));
  EXPECT_EQ(run("graph --map " + (dir / "missing.map").string()), 2);
  EXPECT_EQ(run("graph"), 2);
}

}  // namespace
}  // namespace tracs

#endif  // TRACS_CLI
