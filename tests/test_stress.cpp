// The CI-sized stress run (issue 6): random warehouses x fleets x parameters through plan +
// the independent validator in forked children. No invalid plan, no crash, no hang; unsolved
// runs are allowed but counted. 200 runs in the release builds (about 31 s: an unsolved stay
// run ends only after the search and its retries), 40 under the sanitizers;
// TRACS_STRESS_COUNT overrides.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include "cli_run.hpp"
#include "harness/csv_writer.hpp"
#include "harness/stress.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"

namespace tracs {
namespace {

std::size_t stress_count() {
  if (const char* env = std::getenv("TRACS_STRESS_COUNT")) return std::strtoull(env, nullptr, 10);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return 40;
#else
  return 200;
#endif
}

TEST(Stress, CasesAreSeededAndWithinTheirRanges) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const harness::StressCase c = harness::stress_case(seed);
    const harness::StressCase again = harness::stress_case(seed);
    EXPECT_EQ(c.n, again.n);
    EXPECT_EQ(c.options.rho, again.options.rho);
    EXPECT_EQ(c.layout.block_rows, again.layout.block_rows);
    const Components comp = connected_components(generate_warehouse(c.layout));
    const auto region = static_cast<std::size_t>(comp.size[comp.largest()]);
    EXPECT_GE(c.n, 1u);
    EXPECT_LE(c.n, std::max<std::size_t>(1, region * 3 / 10)) << seed;
    EXPECT_GE(c.options.rho, 0.1);
    EXPECT_LE(c.options.rho, 1.0);
    EXPECT_LE(c.options.headway, 3);
    EXPECT_GE(c.options.router.k, 1);
    EXPECT_LE(c.options.router.k, 6);
    EXPECT_EQ(c.options.reorder, seed % 2 == 1);
    EXPECT_EQ(c.options.improve, seed % 3 == 2);
  }
}

TEST(Stress, EveryPlanValidNoCrashNoHangUnsolvedCounted) {
  test::TempDir dir("stress");
  harness::StressOptions o;
  o.out_dir = dir.path("out");
  o.count = stress_count();
  o.seed = 1;
  o.time_limit_s = 20;  // a run killed at 22 s counts as hung
  o.progress = false;
  const harness::StressSummary s = harness::run_stress(o);
  EXPECT_EQ(s.runs, o.count);
  EXPECT_EQ(s.invalid, 0u);
  EXPECT_EQ(s.crashed, 0u);
  EXPECT_EQ(s.hung, 0u);
  EXPECT_EQ(s.errors, 0u);
  EXPECT_TRUE(s.failed_seeds.empty());
  EXPECT_EQ(s.solved + s.unsolved, o.count);
  EXPECT_EQ(s.unsolved_seeds.size(), s.unsolved);
  EXPECT_GT(s.solved, o.count / 2);  // most small instances are solved

  // The CSV has one row per run, each judged by the validator.
  const harness::CsvTable t = harness::read_csv(dir.path("out") + "/stress.csv");
  ASSERT_EQ(t.rows.size(), o.count);
  const int outcome = t.column("outcome");
  const int seed = t.column("seed");
  const int improve = t.column("improve");
  ASSERT_GE(outcome, 0);
  ASSERT_GE(improve, 0);
  std::set<std::string> unsolved;
  for (const auto& row : t.rows) {
    EXPECT_TRUE(row[outcome] == "solved" || row[outcome] == "unsolved") << row[seed];
    // The improvement phase's searchers: none, or 1, or 2 (its parallel rounds) on seeds = 5 mod 6.
    const std::uint64_t sd = std::stoull(row[seed]);
    EXPECT_EQ(row[improve], sd % 3 != 2 ? "0" : sd % 6 == 5 ? "2" : "1") << row[seed];
    if (row[outcome] == "unsolved") unsolved.insert(row[seed]);
  }
  EXPECT_EQ(unsolved.size(), s.unsolved);
  for (std::uint64_t u : s.unsolved_seeds) {
    EXPECT_TRUE(unsolved.count(std::to_string(u)));
    // Each unsolved instance is kept, readable by our loaders (and other planners').
    const std::string stem = dir.path("out") + fmt::format("/unsolved/stress-{}", u);
    const Grid g = read_map(stem + ".map");
    EXPECT_EQ(read_scen(stem + ".scen").rows.size(),
              static_cast<std::size_t>(std::stoull(t.rows[u - o.seed][t.column("n")])));
    EXPECT_EQ(g.free_count(),
              static_cast<std::size_t>(std::stoull(t.rows[u - o.seed][t.column("free_cells")])));
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path("out") + "/summary.md"));
}

// Free cells with exactly one free neighbour: the ends of dead ends.
std::size_t dead_ends(const Grid& g) {
  std::size_t n = 0;
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) {
    if (!g.is_free(c)) continue;
    int free = 0;
    for (Move m : kMoves) {
      const Cell d = g.step(c, m);
      free += d != kNoCell && g.is_free(d);
    }
    n += free == 1;
  }
  return n;
}

TEST(Stress, RoughenedWarehousesAreSeededKeepTheWallAndHaveDeadEnds) {
  std::size_t changed = 0, ends_regular = 0, ends_rough = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const harness::StressCase c = harness::stress_case(seed, 0.3, true);
    EXPECT_TRUE(c.irregular);
    const Grid g = harness::stress_grid(c);
    const Grid again = harness::stress_grid(harness::stress_case(seed, 0.3, true));
    const Grid regular = generate_warehouse(c.layout);
    ASSERT_EQ(g.width(), regular.width());
    ASSERT_EQ(g.height(), regular.height());
    bool differs = false;
    for (Cell v = 0; v < static_cast<Cell>(g.size()); ++v) {
      EXPECT_EQ(g.is_free(v), again.is_free(v)) << seed;
      differs |= g.is_free(v) != regular.is_free(v);
      const Point p = g.point(v);
      const bool edge = p.x == 0 || p.y == 0 || p.x == g.width() - 1 || p.y == g.height() - 1;
      if (edge && !regular.is_free(v)) {
        EXPECT_FALSE(g.is_free(v)) << seed;  // the wall stays
      }
    }
    changed += differs;
    ends_regular += dead_ends(regular);
    ends_rough += dead_ends(g);
    const Components comp = connected_components(g);
    ASSERT_GE(comp.largest(), 0);
    EXPECT_LE(c.n, std::max<std::size_t>(1, static_cast<std::size_t>(comp.size[comp.largest()]) * 3 / 10));
    EXPECT_EQ(c.options.variant, harness::stress_case(seed).options.variant);  // the other draws
  }
  EXPECT_GE(changed, 90u);
  EXPECT_GT(ends_rough, 2 * ends_regular + 100);
}

// The stress runner on roughened warehouses: irregular blocks and dead ends, the same verdicts.
TEST(Stress, RoughenedWarehousesEveryPlanValidNoCrashNoHang) {
  test::TempDir dir("stress-rough");
  harness::StressOptions o;
  o.out_dir = dir.path("out");
  o.count = std::max<std::size_t>(1, stress_count() / 4);
  o.seed = 1;
  o.time_limit_s = 20;
  o.irregular = true;
  o.progress = false;
  const harness::StressSummary s = harness::run_stress(o);
  EXPECT_EQ(s.runs, o.count);
  EXPECT_TRUE(s.clean()) << s.invalid << " invalid, " << s.crashed << " crashed, " << s.hung << " hung";
  EXPECT_GT(s.solved, o.count / 2);
  const harness::CsvTable t = harness::read_csv(dir.path("out") + "/stress.csv");
  ASSERT_EQ(t.rows.size(), o.count);
  for (const auto& row : t.rows) EXPECT_EQ(row[t.column("irregular")], "1");
}

TEST(Stress, CliRunsAndReportsCounts) {
  test::TempDir dir("stress-cli");
  const auto r = test::run_cli("bench stress --count 5 --seed 7 --out " + dir.path("o"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stress: 5 runs: solved "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("invalid 0 crashed 0 hung 0"), std::string::npos) << r.output;
}

// --keep-instances writes every run's map and scen, from which `tracs plan` with the row's
// settings repeats the run: seed 6 is a stay run with none of the optional passes.
TEST(Stress, KeptInstancesReplayToTheSamePlan) {
  test::TempDir dir("stress-keep");
  const std::string out = dir.path("o");
  const auto r = test::run_cli("bench stress --count 2 --seed 6 --keep-instances --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* seed : {"6", "7"}) {
    for (const char* ext : {".map", ".scen"}) {
      EXPECT_TRUE(std::filesystem::exists(out + "/instances/stress-" + seed + ext)) << seed << ext;
    }
  }
  const harness::CsvTable t = harness::read_csv(out + "/stress.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  const auto& row = t.rows[0];
  ASSERT_EQ(row[t.column("variant")], "stay");
  ASSERT_EQ(row[t.column("reorder")], "0");
  ASSERT_EQ(row[t.column("improve")], "0");
  const std::string inst = out + "/instances/stress-6";
  const auto plan =
      test::run_cli("plan --map " + inst + ".map --scen " + inst + ".scen -N " + row[t.column("n")] +
                    " --rho " + row[t.column("rho")] + " --headway " + row[t.column("headway")] + " -k " +
                    row[t.column("k")] + " --time-limit 10");
  ASSERT_EQ(plan.code, 0) << plan.output;
  EXPECT_NE(plan.output.find(" flowtime=" + row[t.column("flowtime")] + " "), std::string::npos)
      << plan.output << "\nCSV flowtime " << row[t.column("flowtime")];
  EXPECT_NE(plan.output.find(" makespan=" + row[t.column("makespan")] + " "), std::string::npos)
      << plan.output;
}

}  // namespace
}  // namespace tracs
