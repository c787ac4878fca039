// The benchmark harness pieces: peer command templates, runs.csv, the forked-child runner and
// the plan-derived traffic counts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "harness/child_process.hpp"
#include "harness/csv_writer.hpp"
#include "harness/peer_command.hpp"
#include "harness/plan_stats.hpp"

namespace fs = std::filesystem;
using namespace tracs;
using namespace tracs::harness;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tracs-harness-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(PeerCommand, ParsesNameAndTemplate) {
  const PeerSpec p = parse_peer("lacam3=lacam3 -m {map} -i {scen} -N {n} -o {out}");
  EXPECT_EQ(p.name, "lacam3");
  EXPECT_EQ(p.command, "lacam3 -m {map} -i {scen} -N {n} -o {out}");
}

TEST(PeerCommand, RejectsBadSpecs) {
  EXPECT_THROW(parse_peer("no-equals-sign"), std::invalid_argument);
  EXPECT_THROW(parse_peer("=cmd {out}"), std::invalid_argument);
  EXPECT_THROW(parse_peer("tracs=cmd {out}"), std::invalid_argument);
  EXPECT_THROW(parse_peer("a/b=cmd {out}"), std::invalid_argument);
  EXPECT_THROW(parse_peer("p=   "), std::invalid_argument);
  EXPECT_THROW(parse_peer("p=cmd -m {map}"), std::invalid_argument);  // never writes {out}
  try {
    parse_peer("p=cmd {out} {timelimit}");
    FAIL() << "unknown placeholder accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("{timelimit}"), std::string::npos);
  }
}

TEST(PeerCommand, ExpandsAndQuotesOnlyUnsafeValues) {
  const std::string cmd =
      expand_command("p -m {map} -N {n} -o {out} -t {time_limit} {seed}", {{"map", "/tmp/a.map"},
                                                                           {"n", "20"},
                                                                           {"out", "/tmp/my plan's.txt"},
                                                                           {"time_limit", "600"},
                                                                           {"seed", "3"}});
  EXPECT_EQ(cmd, "p -m /tmp/a.map -N 20 -o '/tmp/my plan'\\''s.txt' -t 600 3");
  // Braces that are not placeholders (shell groups, awk) pass through untouched.
  EXPECT_EQ(expand_command("{ echo {n}; } && awk '{print $1}'", {{"n", "5"}}),
            "{ echo 5; } && awk '{print $1}'");
}

TEST(CsvWriter, QuotesAndReadsBack) {
  const fs::path d = fresh_dir("csv");
  {
    CsvWriter w(d / "runs.csv", {"a", "b", "c"});
    w.append({"1", "x,y", "say \"hi\""});
    w.append({"", "line\nbreak", "z"});
    EXPECT_THROW(w.append({"too", "few"}), std::invalid_argument);
  }
  std::ifstream in(d / "runs.csv");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "a,b,c");
  const CsvTable t = read_csv(d / "runs.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", "x,y", "say \"hi\""}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"", "line\nbreak", "z"}));
  EXPECT_EQ(t.column("c"), 2);
  EXPECT_EQ(t.column("nope"), -1);
  fs::remove_all(d);
}

TEST(ChildProcess, ReturnsTheChildsOutputAndPeakRss) {
  const ChildResult r = run_in_child(
      [](std::string& out) {
        std::vector<char> block(64 << 20, 1);  // touch 64 MiB so the peak shows it
        out = std::string(200000, 'x') + std::to_string(block[12345]);
      },
      std::chrono::seconds(20));
  EXPECT_EQ(r.status, ChildStatus::kExited);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output.size(), 200001u);  // larger than a pipe buffer: drained while running
  EXPECT_GE(r.peak_rss_mb, 64.0);
}

TEST(ChildProcess, DrainReadsWhatAPipeHoldsWithoutWaiting) {
  // What wait_for reads after the child is reaped: the last bytes a child wrote after the
  // parent's last poll and before it exited.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::string out;
  EXPECT_TRUE(drain_available(fds[0], out));  // empty, writer open: returns at once
  EXPECT_EQ(out, "");
  ASSERT_EQ(::write(fds[1], "report", 6), 6);
  EXPECT_TRUE(drain_available(fds[0], out));  // the writer may send more
  EXPECT_EQ(out, "report");
  ASSERT_EQ(::write(fds[1], " end", 4), 4);
  ::close(fds[1]);
  EXPECT_FALSE(drain_available(fds[0], out));  // the rest, then EOF
  EXPECT_EQ(out, "report end");
  ::close(fds[0]);
}

TEST(ChildProcess, AThrowingChildExitsWithCode3) {
  const ChildResult r =
      run_in_child([](std::string&) { throw std::runtime_error("boom"); }, std::chrono::seconds(20));
  EXPECT_EQ(r.status, ChildStatus::kExited);
  EXPECT_EQ(r.exit_code, 3);
}

TEST(ChildProcess, TimeoutKillsTheWholeProcessGroup) {
  const fs::path d = fresh_dir("timeout");
  const auto t0 = std::chrono::steady_clock::now();
  // The shell's background grandchild would touch the file after 1 s if it survived.
  const ChildResult r = run_shell("(sleep 1; touch " + (d / "survivor").string() + ") & sleep 60",
                                  std::chrono::milliseconds(300), d / "log.txt");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, ChildStatus::kTimedOut);
  EXPECT_LT(s, 1.0);
  ::usleep(1500000);
  EXPECT_FALSE(fs::exists(d / "survivor"));
  fs::remove_all(d);
}

TEST(ChildProcess, ShellExitCodeAndLog) {
  const fs::path d = fresh_dir("shell");
  const ChildResult r = run_shell("echo hello; exit 7", std::chrono::seconds(20), d / "log.txt");
  EXPECT_EQ(r.status, ChildStatus::kExited);
  EXPECT_EQ(r.exit_code, 7);
  std::ifstream in(d / "log.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "hello");
  fs::remove_all(d);
}

TEST(PlanStats, CountsVisitsAndHoldsFromThePlan) {
  // 4x1 corridor; robot 0 waits twice at x=0 before moving to x=2, robot 1 sits at x=3.
  const Grid grid(4, 1, {1, 1, 1, 1});
  Instance inst;
  inst.starts = {0, 3};
  inst.goals = {2, 3};
  Solution sol;
  sol.paths = {{0, 0, 0, 1, 2, 2}, {3, 3, 3, 3, 3, 3}};
  const PlanStats s = plan_stats(grid, inst, sol);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0);
  EXPECT_EQ(s.robots_at_goal, 2);
  EXPECT_EQ(s.cell_visits, 2);
  EXPECT_EQ(s.held_events, 2);  // the two waits before its first move; the final wait is not
  EXPECT_EQ(s.visits_per_cell, (std::vector<std::int32_t>{0, 1, 1, 0}));
  EXPECT_EQ(s.held_per_cell, (std::vector<std::int32_t>{2, 0, 0, 0}));
  sol.paths[0] = {0, 1, 1};  // stops short of its goal
  EXPECT_DOUBLE_EQ(plan_stats(grid, inst, sol).success_rate, 0.5);
  EXPECT_EQ(flowtime_lower_bound(grid, inst), 2);
}
