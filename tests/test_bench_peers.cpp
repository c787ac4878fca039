// `tracs bench` with peer planners: small scripts in tests/data/peers stand in for lacam3 and
// friends (a valid plan, an invalid one, one that hangs); the rows must say what happened.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "harness/csv_writer.hpp"
#include "harness/plan_check.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"

namespace fs = std::filesystem;
using namespace tracs;
using namespace tracs::harness;

namespace {

const fs::path kData = TRACS_TEST_DATA;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tracs-peers-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::map<std::string, std::string> row_of(const CsvTable& t, const std::string& planner) {
  std::map<std::string, std::string> m;
  const int p = t.column("planner");
  for (const auto& r : t.rows) {
    if (r[static_cast<std::size_t>(p)] != planner) continue;
    for (std::size_t i = 0; i < t.columns.size(); ++i) m[t.columns[i]] = r[i];
  }
  return m;
}

}  // namespace

TEST(PlanCheck, PartialPlanIsInvalidButRecognised) {
  const Grid grid = read_map(kData / "bench/tiny.map");
  const Instance inst = make_instance(grid, read_scen(kData / "bench/tiny.scen"), 2);
  const PlanCheck ok = check_plan_file(grid, inst, kData / "bench/tiny-valid.txt", Variant::kStay);
  EXPECT_TRUE(ok.valid);
  EXPECT_EQ(ok.soc, 4);
  EXPECT_EQ(ok.makespan, 2);
  const PlanCheck part = check_plan_file(grid, inst, kData / "bench/tiny-partial.txt", Variant::kStay);
  EXPECT_TRUE(part.readable);
  EXPECT_FALSE(part.valid);
  EXPECT_TRUE(part.only_goal_violations);
  EXPECT_EQ(part.stats.robots_at_goal, 1);
  const PlanCheck bad = check_plan_file(grid, inst, kData / "bench/tiny-invalid.txt", Variant::kStay);
  EXPECT_FALSE(bad.valid);
  EXPECT_FALSE(bad.only_goal_violations);
  const PlanCheck none = check_plan_file(grid, inst, kData / "bench/missing.txt", Variant::kStay);
  EXPECT_FALSE(none.readable);
}

#ifdef TRACS_CLI
TEST(BenchPeers, ValidInvalidAndHangingPeersGetHonestRows) {
  const fs::path out = fresh_dir("movingai");
  const fs::path peers = kData / "peers";
  const std::string cmd =
      std::string(TRACS_CLI) + " bench movingai --no-tracs --no-figures --time-limit 0.5" + " --map " +
      (kData / "bench/tiny.map").string() + " --scens " + (kData / "bench/tiny.scen").string() +
      " --n 2 --out " + out.string() + " --peer 'good=sh " + (peers / "copy_valid.sh").string() + " {out}'" +
      " --peer 'bad=sh " + (peers / "write_invalid.sh").string() + " {out}'" + " --peer 'hang=sh " +
      (peers / "hang.sh").string() + " {out}' 2>/dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0);  // the hanging peer was cut at 0.5 s + 1 s grace, not left to sleep

  const CsvTable t = read_csv(out / "runs.csv");
  for (const char* col : {"planner",      "map",          "scen",        "n",
                          "seed",         "variant",      "solved",      "valid",
                          "success_rate", "planning_ms",  "graph_ms",    "makespan",
                          "flowtime",     "lower_bound",  "cell_visits", "contention_events",
                          "peak_rss_mb",  "time_limit_s", "status",      "command"}) {
    EXPECT_GE(t.column(col), 0) << col;
  }
  ASSERT_EQ(t.rows.size(), 3u);

  auto good = row_of(t, "good");
  EXPECT_EQ(good["status"], "ok");
  EXPECT_EQ(good["valid"], "true");
  EXPECT_EQ(good["solved"], "true");
  EXPECT_EQ(good["success_rate"], "1.0000");
  EXPECT_EQ(good["makespan"], "2");
  EXPECT_EQ(good["flowtime"], "4");
  EXPECT_EQ(good["lower_bound"], "4");
  EXPECT_EQ(good["cell_visits"], "4");
  EXPECT_EQ(good["map"], "tiny");
  EXPECT_EQ(good["n"], "2");

  auto bad = row_of(t, "bad");
  EXPECT_EQ(bad["status"], "invalid");
  EXPECT_EQ(bad["valid"], "false");
  EXPECT_EQ(bad["solved"], "false");
  EXPECT_EQ(bad["success_rate"], "0.0000");  // it claimed solved=1; the validator decides
  EXPECT_NE(bad["message"].find("bad move"), std::string::npos);

  auto hang = row_of(t, "hang");
  EXPECT_EQ(hang["status"], "timeout");
  EXPECT_EQ(hang["valid"], "false");
  EXPECT_EQ(hang["success_rate"], "0.0000");

  EXPECT_TRUE(fs::exists(out / "summary.md"));
  fs::remove_all(out);
}

TEST(BenchPeers, SeededInstancesAreWrittenForPeersAndReproducible) {
  // A peer that copies the scen it was given shows the harness wrote the instance files.
  const fs::path out = fresh_dir("fixed");
  const std::string base = std::string(TRACS_CLI) +
                           " bench fixed-scene --no-tracs --no-figures --time-limit 5 --map " +
                           (kData / "bench/tiny.map").string() + " --n 2,3 --seeds 2 --out ";
  const std::string peer = " --peer 'echo=cp {scen} {out}.scen; cp {map} {out}.map' 2>/dev/null";
  ASSERT_EQ(std::system((base + out.string() + peer).c_str()), 0);
  const CsvTable t = read_csv(out / "runs.csv");
  ASSERT_EQ(t.rows.size(), 4u);  // N in {2,3} x seeds {1,2}
  const int status = t.column("status");
  for (const auto& r : t.rows) EXPECT_EQ(r[static_cast<std::size_t>(status)], "no_output");
  const fs::path scen = out / "instances/tiny-n3-s2.scen";
  ASSERT_TRUE(fs::exists(scen));
  EXPECT_EQ(read_scen(scen).rows.size(), 3u);
  EXPECT_TRUE(fs::exists(out / "instances/tiny.map"));
  // Same seed, same instance: a second run writes identical files.
  const fs::path again = fresh_dir("fixed-again");
  ASSERT_EQ(std::system((base + again.string() + peer).c_str()), 0);
  std::ifstream a(scen), b(again / "instances/tiny-n3-s2.scen");
  const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(sa, sb);
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(BenchPeers, TracsRunsCarryTheReorderAndImproveFlags) {
  // --reorder, --improve and --improve-threads reach the TRACS child: its parameters in
  // runs.csv say so, and the plans validate.
  const fs::path out = fresh_dir("reorder");
  const std::string cmd = std::string(TRACS_CLI) +
                          " bench fixed-scene --no-figures --variant stay --reorder --improve 0.05 "
                          "--improve-threads 2 --time-limit 5 "
                          "--map " +
                          (kData / "bench/tiny.map").string() + " --n 2,3 --seeds 1 --out " + out.string() +
                          " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const CsvTable t = read_csv(out / "runs.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  const auto reorder = static_cast<std::size_t>(t.column("tracs.reorder"));
  const auto improve = static_cast<std::size_t>(t.column("tracs.improve"));
  const auto improve_s = static_cast<std::size_t>(t.column("tracs.improve_s"));
  const auto improve_threads = static_cast<std::size_t>(t.column("tracs.improve_threads"));
  const auto valid = static_cast<std::size_t>(t.column("valid"));
  for (const auto& r : t.rows) {
    EXPECT_EQ(r[reorder], "true");
    EXPECT_EQ(r[improve], "true");
    EXPECT_EQ(r[improve_s], "0.05");
    EXPECT_EQ(r[improve_threads], "2");
    EXPECT_EQ(r[valid], "true");
  }
  fs::remove_all(out);
}

TEST(BenchPeers, BudgetLadderStopsAtTheFirstFailure) {
  const fs::path out = fresh_dir("budget");
  const std::string cmd =
      std::string(TRACS_CLI) + " bench budget --no-tracs --no-figures --budget 5 --start 1 --map " +
      (kData / "bench/tiny.map").string() + " --out " + out.string() + " --peer 'bad=sh " +
      (kData / "peers/write_invalid.sh").string() + " {out}' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const CsvTable t = read_csv(out / "runs.csv");
  ASSERT_EQ(t.rows.size(), 1u);  // N=1 failed, so N=2, 4, 8 were never tried
  auto r = row_of(t, "bad");
  EXPECT_EQ(r["n"], "1");
  EXPECT_EQ(r["within_budget"], "false");
  EXPECT_EQ(r["budget_s"], "5");
  std::ifstream md(out / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| bad | none |"), std::string::npos);
  fs::remove_all(out);
}

TEST(BenchPeers, RejectsBadPeerSpecsAsBadInput) {
  const fs::path out = fresh_dir("badspec");
  const std::string cmd = std::string(TRACS_CLI) + " bench movingai --no-tracs --map " +
                          (kData / "bench/tiny.map").string() + " --scens " +
                          (kData / "bench/tiny.scen").string() + " --n 2 --out " + out.string() +
                          " --peer 'x=planner -m {map}' 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  fs::remove_all(out);
}
#endif
