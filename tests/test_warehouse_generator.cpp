#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/rough_layout.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/warehouse_generator.hpp"

namespace tracs {
namespace {

using test::run_cli;
using test::TempDir;

std::size_t expected_free(const WarehouseLayout& l) {
  const std::size_t w = static_cast<std::size_t>(l.width());
  const std::size_t h = static_cast<std::size_t>(l.height());
  const std::size_t wall = l.wall ? 2 * w + 2 * h - 4 : 0;
  const std::size_t shelves =
      static_cast<std::size_t>(l.block_rows) * l.block_cols * l.shelf_length * l.shelf_depth;
  return w * h - wall - shelves;
}

TEST(WarehouseGenerator, PresetsHaveTheirExactSizeAndOneRegion) {
  const std::vector<std::string> names = warehouse_preset_names();
  ASSERT_EQ(names, (std::vector<std::string>{"81x125", "207x457", "307x927"}));
  for (const std::string& name : names) {
    const WarehouseLayout l = warehouse_preset(name);
    const Grid g = generate_warehouse(l);
    EXPECT_EQ(fmt::format("{}x{}", g.height(), g.width()), name);
    EXPECT_EQ(g.free_count(), expected_free(l)) << name;
    const Components c = connected_components(g);
    EXPECT_EQ(c.size.size(), 1u) << name;
    EXPECT_EQ(static_cast<std::size_t>(c.size[0]), g.free_count()) << name;
    EXPECT_EQ(l.shelf_depth, 2) << name;  // MovingAI style: 2-deep shelf rows
    EXPECT_EQ(l.aisle_width, 1) << name;  // separated by 1-wide aisles
  }
}

TEST(WarehouseGenerator, ReproducesMovingAiWarehouse) {
  WarehouseLayout l;
  l.shelf_length = 10;
  l.shelf_depth = 2;
  l.aisle_width = 1;
  l.cross_aisle_width = 1;
  l.block_rows = 20;
  l.block_cols = 10;
  l.border = 1;
  l.workstation_left = l.workstation_right = 24;
  const Grid g = generate_warehouse(l);
  const Grid ref = read_map(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  ASSERT_EQ(g.width(), ref.width());
  ASSERT_EQ(g.height(), ref.height());
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    ASSERT_EQ(g.is_free(c), ref.is_free(c)) << "at (" << g.point(c).x << "," << g.point(c).y << ")";
  }
}

TEST(WarehouseGenerator, LayoutVariantsStayConnected) {
  WarehouseLayout l;
  l.block_rows = 3;
  l.block_cols = 4;
  l.shelf_depth = 3;
  l.aisle_width = 2;
  l.border = 0;
  l.workstation_left = 0;
  l.workstation_right = 3;
  l.wall = false;
  const Grid g = generate_warehouse(l);
  EXPECT_EQ(g.width(), 3 + 4 * 10 + 3);
  EXPECT_EQ(g.height(), 3 * 3 + 2 * 2);
  EXPECT_EQ(g.free_count(), expected_free(l));
  EXPECT_EQ(connected_components(g).size.size(), 1u);
  EXPECT_FALSE(g.is_free(Point{0, 0}));  // shelf corner touches the map edge
  EXPECT_TRUE(g.is_free(Point{10, 0}));  // cross aisle
}

TEST(WarehouseGenerator, BadInputIsRejected) {
  try {
    warehouse_preset("100x100");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown warehouse preset '100x100' (valid: 81x125, 207x457, 307x927)");
  }
  WarehouseLayout l;
  l.aisle_width = 0;
  EXPECT_THROW(generate_warehouse(l), std::invalid_argument);
  l = WarehouseLayout{};
  l.border = -1;
  EXPECT_THROW(generate_warehouse(l), std::invalid_argument);
  l = WarehouseLayout{};
  l.block_rows = 1'000'000;
  EXPECT_THROW(generate_warehouse(l), std::invalid_argument);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliGenerate, WarehouseAndScen) {
  TempDir dir("generate");
  const std::string map = dir.path("wh.map");
  auto r = run_cli("generate warehouse --preset 81x125 -o " + map);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, fmt::format("wrote {}: height 81 x width 125, 5557 free cells, 1 free region\n", map));
  const Grid g = read_map(map);
  EXPECT_EQ(g.height(), 81);
  EXPECT_EQ(g.width(), 125);

  const std::string a = dir.path("a.scen");
  const std::string b = dir.path("b.scen");
  const std::string c = dir.path("c.scen");
  ASSERT_EQ(run_cli(fmt::format("generate scen --map {} -n 300 --seed 5 -o {}", map, a)).code, 0);
  ASSERT_EQ(run_cli(fmt::format("generate scen --map {} -n 300 --seed 5 -o {}", map, b)).code, 0);
  ASSERT_EQ(run_cli(fmt::format("generate scen --map {} -n 300 --seed 6 -o {}", map, c)).code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
  const Scenario s = read_scen(a);
  ASSERT_EQ(s.rows.size(), 300u);
  EXPECT_EQ(s.rows[0].map, "wh.map");
  const Instance inst = make_instance(g, s, 300);  // distinct, free, reachable
  EXPECT_EQ(std::set<Cell>(inst.starts.begin(), inst.starts.end()).size(), 300u);
  EXPECT_EQ(std::set<Cell>(inst.goals.begin(), inst.goals.end()).size(), 300u);
}

TEST(CliGenerate, LayoutOptionsOverrideThePreset) {
  TempDir dir("generate-opts");
  const std::string map = dir.path("wh.map");
  const auto r = run_cli("generate warehouse --block-rows 4 --block-cols 3 --workstation-width 5 -o " + map);
  ASSERT_EQ(r.code, 0) << r.output;
  WarehouseLayout l;
  l.block_rows = 4;
  l.block_cols = 3;
  l.workstation_left = l.workstation_right = 5;
  const Grid g = read_map(map);
  EXPECT_EQ(g.width(), l.width());
  EXPECT_EQ(g.height(), l.height());
  EXPECT_EQ(g.free_count(), expected_free(l));
}

// --roughen SEED: the same layout made irregular (rough_layout.hpp), the same map for a seed,
// another for another seed, and the wall ring kept.
TEST(CliGenerate, RoughenMakesAnIrregularLayoutFromItsSeed) {
  TempDir dir("generate-rough");
  const std::string plain = dir.path("plain.map"), a = dir.path("a.map"), b = dir.path("b.map"),
                    c = dir.path("c.map");
  const std::string layout = "generate warehouse --block-rows 4 --block-cols 3 --workstation-width 5";
  ASSERT_EQ(run_cli(layout + " -o " + plain).code, 0);
  ASSERT_EQ(run_cli(layout + " --roughen 3 -o " + a).code, 0);
  ASSERT_EQ(run_cli(layout + " --roughen 3 -o " + b).code, 0);
  ASSERT_EQ(run_cli(layout + " --roughen 4 -o " + c).code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
  EXPECT_NE(slurp(a), slurp(plain));
  const Grid g = read_map(a), p = read_map(plain);
  ASSERT_EQ(g.width(), p.width());
  ASSERT_EQ(g.height(), p.height());
  for (int x = 0; x < g.width(); ++x) {
    EXPECT_FALSE(g.is_free(Point{x, 0}));
    EXPECT_FALSE(g.is_free(Point{x, g.height() - 1}));
  }
  const Grid r = roughen(p, 3);  // the library call gives the same map
  for (Cell v = 0; v < static_cast<Cell>(g.size()); ++v) ASSERT_EQ(g.is_free(v), r.is_free(v));
  EXPECT_EQ(run_cli(layout + " --roughen -1 -o " + dir.path("bad.map")).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path("bad.map")));
}

TEST(RoughLayout, OddSettingsAreClampedAndAnEmptyGridStaysEmpty) {
  EXPECT_EQ(roughen(Grid(), 1).size(), 0u);
  WarehouseLayout l;
  l.block_rows = 3;
  l.block_cols = 3;
  const Grid g = generate_warehouse(l);
  RoughLayout none;
  none.remove_block = 0;
  none.rectangles_max = -3;  // as 0
  none.rectangle_side_max = 0;
  none.pillar_share_max = -1;  // as 0
  const Grid same = roughen(g, 5, none);
  ASSERT_EQ(same.size(), g.size());
  for (Cell v = 0; v < static_cast<Cell>(g.size()); ++v) EXPECT_EQ(same.is_free(v), g.is_free(v));
  RoughLayout all;
  all.remove_block = 1;  // every shelf block goes: only the wall ring is left blocked
  all.rectangles_max = 0;
  all.pillar_share_max = 0;
  const Grid open = roughen(g, 5, all);
  for (Cell v = 0; v < static_cast<Cell>(g.size()); ++v) {
    const Point p = g.point(v);
    const bool edge = p.x == 0 || p.y == 0 || p.x == g.width() - 1 || p.y == g.height() - 1;
    EXPECT_EQ(open.is_free(v), !edge) << p.x << "," << p.y;
  }
}

TEST(CliGenerate, BadInputWritesNothing) {
  TempDir dir("generate-bad");
  const std::string out = dir.path("out.map");
  auto r = run_cli("generate warehouse --preset 9x9 -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown warehouse preset '9x9' (valid: 81x125, 207x457, 307x927)"),
            std::string::npos)
      << r.output;
  r = run_cli("generate warehouse --shelf-length 0 -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("shelf_length must be >= 1, got 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));

  const std::string map = dir.file("tiny.map", "type octile\nheight 1\nwidth 3\nmap\n.@.\n");
  const std::string scen = dir.path("out.scen");
  r = run_cli(fmt::format("generate scen --map {} -n 2 --seed 1 -o {}", map, scen));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("2 robots asked but the largest free region has only 1 cells"), std::string::npos)
      << r.output;
  r = run_cli(fmt::format("generate scen --map {} -n 1 -o {}", dir.path("none.map"), scen));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(dir.path("none.map") + ": no such file"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(scen));
}

TEST(CliGenerate, BundledExampleIsWhatItsCommandsMake) {
  // examples/README.md names the commands; running them again must give the same bytes.
  const std::string examples = std::string(TRACS_TEST_DATA) + "/../../examples";
  TempDir dir("generate-example");
  const std::string map = dir.path("warehouse-small.map");
  const std::string scen = dir.path("warehouse-small.scen");
  ASSERT_EQ(run_cli("generate warehouse --shelf-length 8 --block-rows 9 --block-cols 5 "
                    "--workstation-width 6 -o " +
                    map)
                .code,
            0);
  ASSERT_EQ(run_cli(fmt::format("generate scen --map {} -n 150 --seed 1 -o {}", map, scen)).code, 0);
  EXPECT_EQ(slurp(map), slurp(examples + "/warehouse-small.map"));
  EXPECT_EQ(slurp(scen), slurp(examples + "/warehouse-small.scen"));
  const Grid g = read_map(examples + "/warehouse-small.map");
  EXPECT_EQ(make_instance(g, read_scen(examples + "/warehouse-small.scen"), 150).size(), 150u);
}

}  // namespace
}  // namespace tracs
