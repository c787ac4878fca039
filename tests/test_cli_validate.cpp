// `tracs validate` end to end: exit codes and messages for every violation class, a real
// multi-robot plan in lacam3's format, and unreadable input.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_run.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/validator.hpp"

namespace tracs {
namespace {

using test::run_cli;
using test::TempDir;

// 5x3 with one shelf cell at (1,1).
const char* kMap = "type octile\nheight 3\nwidth 5\nmap\n.....\n.@...\n.....\n";

std::string scen(std::initializer_list<std::array<int, 4>> robots) {
  std::string s = "version 1\n";
  for (const auto& r : robots) {
    s += fmt::format("0\tv.map\t5\t3\t{}\t{}\t{}\t{}\t0\n", r[0], r[1], r[2], r[3]);
  }
  return s;
}

// r0 (0,0) -> (3,0), r1 (4,2) -> (3,2)
const std::string kScenA = scen({{0, 0, 3, 0}, {4, 2, 3, 2}});
// r0 (0,0) -> (4,0), r1 (4,0) -> (0,2): they meet on the top row
const std::string kScenB = scen({{0, 0, 4, 0}, {4, 0, 0, 2}});

std::string text_plan(const std::string& steps) { return "agents=2\nsolved=1\nsolution=\n" + steps; }

struct Case {
  const char* name;
  std::string scen;
  std::string plan;
  int code;
  const char* expect;
};

TEST(CliValidate, EveryViolationClass) {
  const std::vector<Case> cases = {
      {"valid", kScenA, text_plan("0:(0,0),(4,2),\n1:(1,0),(3,2),\n2:(2,0),(3,2),\n3:(3,0),(3,2),\n"), 0,
       "valid soc=4 makespan=3\n"},
      {"unsolved", kScenA,
       "agents=2\nsolved=0\nsoc=0\nmakespan=0\nstarts=(0,0),(4,2),\ngoals=(3,0),(3,2),\nsolution=\n", 1,
       "  the file says solved=0\n  robot count: the plan has 0 paths, the instance 2 robots"},
      {"robot_count", kScenA, text_plan("0:(0,0),\n1:(1,0),\n2:(2,0),\n3:(3,0),\n"), 1,
       "robot count: the plan has 1 paths, the instance 2 robots"},
      {"missing_step", kScenA, text_plan("0:(0,0),(4,2),\n1:(1,0),(3,2),\n3:(3,0),(3,2),\n"), 1,
       "missing step 2: robot 0 has no cell\n  missing step 2: robot 1 has no cell"},
      {"wrong_start", kScenA,
       text_plan("0:(0,1),(4,2),\n1:(0,0),(3,2),\n2:(1,0),(3,2),\n3:(2,0),(3,2),\n4:(3,0),(3,2),\n"), 1,
       "wrong start: robot 0 starts at (0,1), its start is (0,0)"},
      {"wrong_goal", kScenA, text_plan("0:(0,0),(4,2),\n1:(1,0),(4,2),\n2:(2,0),(4,2),\n3:(3,0),(4,2),\n"), 1,
       "wrong goal: robot 1 ends at (4,2) at step 3, its goal is (3,2)"},
      {"bad_move", kScenA, text_plan("0:(0,0),(4,2),\n1:(2,0),(3,2),\n2:(3,0),(3,2),\n"), 1,
       "bad move at step 1: robot 0 jumps from (0,0) to (2,0)"},
      {"blocked_cell", kScenA,
       text_plan("0:(0,0),(4,2),\n1:(1,0),(3,2),\n2:(1,1),(3,2),\n3:(2,1),(3,2),\n4:(2,0),(3,2),\n"
                 "5:(3,0),(3,2),\n"),
       1, "blocked cell at step 2: robot 0 on (1,1)"},
      {"vertex_conflict", kScenB,
       text_plan("0:(0,0),(4,0),\n1:(1,0),(3,0),\n2:(2,0),(2,0),\n3:(3,0),(2,1),\n4:(4,0),(2,2),\n"
                 "5:(4,0),(1,2),\n6:(4,0),(0,2),\n"),
       1, "vertex conflict at step 2: robots 0 and 1 both at (2,0)"},
      {"swap_conflict", kScenB,
       text_plan("0:(0,0),(4,0),\n1:(1,0),(4,0),\n2:(2,0),(3,0),\n3:(3,0),(2,0),\n4:(4,0),(2,1),\n"
                 "5:(4,0),(2,2),\n6:(4,0),(1,2),\n7:(4,0),(0,2),\n"),
       1, "swap conflict at step 3: robots 0 and 1 swap (2,0) and (3,0)"},
  };
  TempDir dir("validate-classes");
  const std::string map = dir.file("v.map", kMap);
  for (const Case& c : cases) {
    const std::string s = dir.file(std::string(c.name) + ".scen", c.scen);
    const std::string p = dir.file(std::string(c.name) + ".txt", c.plan);
    const auto r = run_cli(fmt::format("validate --map {} --scen {} -N 2 --solution {}", map, s, p));
    EXPECT_EQ(r.code, c.code) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.name << "\n" << r.output;
    if (c.code == 1) {
      EXPECT_EQ(r.output.rfind("invalid (stay plan, 2 robots): ", 0), 0u) << r.output;
    }
  }
}

TEST(CliValidate, VariantFromJsonAndOverride) {
  TempDir dir("validate-variant");
  const std::string map = dir.file("v.map", kMap);
  // r0 reaches (2,0) at step 2 and vanishes; r1 runs through (2,0) at step 4.
  const std::string s = dir.file("v.scen", scen({{0, 0, 2, 0}, {4, 0, 0, 0}}));
  const std::string p =
      dir.file("v.json",
               "{\"variant\":\"vanish\",\"map\":\"v.map\",\"agents\":[\n"
               "{\"id\":0,\"start\":[0,0],\"goal\":[2,0],\"finish\":2,\"path\":[[0,0],[1,0],[2,0]]},\n"
               "{\"id\":1,\"start\":[4,0],\"goal\":[0,0],\"finish\":6,"
               "\"path\":[[4,0],[4,0],[4,0],[3,0],[2,0],[1,0],[0,0]]}],\"metrics\":{},\"params\":{}}\n");
  const std::string base = fmt::format("validate --map {} --scen {} -N 2 --solution {}", map, s, p);
  auto r = run_cli(base);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "valid soc=8 makespan=6\n");
  r = run_cli(base + " --variant stay");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("invalid (stay plan, 2 robots)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vertex conflict at step 4: robots 0 and 1 both at (2,0)"), std::string::npos)
      << r.output;
}

TEST(CliValidate, WrongHeaderClaimsAreWarnedAbout) {
  TempDir dir("validate-claims");
  const std::string map = dir.file("v.map", kMap);
  const std::string s = dir.file("v.scen", kScenA);
  const std::string p =
      dir.file("p.txt",
               "agents=2\nsoc=99\nmakespan=3\nstarts=(0,0),(4,1),\ngoals=(3,0),(3,2),\nsolution=\n"
               "0:(0,0),(4,2),\n1:(1,0),(3,2),\n2:(2,0),(3,2),\n3:(3,0),(3,2),\n");
  const auto r = run_cli(fmt::format("validate --map {} --scen {} -N 2 --solution {}", map, s, p));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid soc=4 makespan=3\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: the file claims soc=99 makespan=3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: the file's starts= differ from the scen"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("goals="), std::string::npos) << r.output;
}

TEST(CliValidate, UnreadableInputExitsTwo) {
  TempDir dir("validate-bad");
  const std::string map = dir.file("v.map", kMap);
  const std::string s = dir.file("v.scen", kScenA);
  const std::string good = dir.file("good.txt", text_plan("0:(0,0),(4,2),\n"));
  const std::string garbled = dir.file("bad.txt", text_plan("0:(0,0),(4,2\n"));
  struct Bad {
    std::string args;
    std::string expect;
  };
  const std::vector<Bad> bad = {
      {fmt::format("--map {} --scen {} -N 2 --solution {}", map, s, dir.path("none.txt")),
       dir.path("none.txt") + ": no such file"},
      {fmt::format("--map {} --scen {} -N 2 --solution {}", map, s, garbled),
       garbled + ":4: expected ')' at 'end of line'"},
      {fmt::format("--map {} --scen {} -N 3 --solution {}", map, s, good),
       s + ": 3 robots asked but the scen holds only 2"},
      {fmt::format("--map {} --scen {} -N 2 --solution {}", dir.path("none.map"), s, good),
       dir.path("none.map") + ": no such file"},
      {fmt::format("--map {} --scen {} -N 2 --solution {} --variant hover", map, s, good), "hover"},
      {fmt::format("--map {} --scen {} --solution {}", map, s, good), "--agents is required"},
  };
  for (const Bad& b : bad) {
    const auto r = run_cli("validate " + b.args);
    EXPECT_EQ(r.code, 2) << b.args << "\n" << r.output;
    EXPECT_NE(r.output.find(b.expect), std::string::npos) << b.args << "\n" << r.output;
  }
}

// A 50-robot plan for the MovingAI warehouse in lacam3's format (tests/data/
// make_warehouse_plan.py wrote it, with soc and makespan computed the lacam3 way).
const std::string kData = TRACS_TEST_DATA;
const std::string kWhMap = kData + "/warehouse-10-20-10-2-1.map";
const std::string kWhScen = kData + "/warehouse-10-20-10-2-1-random-1.scen";
const std::string kWhPlan = kData + "/warehouse-10-20-10-2-1-random-1-N50.txt";

TEST(CliValidate, RealMultiRobotPlanMatchesItsHeader) {
  const Grid g = read_map(kWhMap);
  const SolutionFile f = read_solution(kWhPlan, g);
  ASSERT_TRUE(f.agents && f.soc && f.makespan);
  ASSERT_GE(*f.agents, 20u);
  const Instance inst = make_instance(g, read_scen(kWhScen), *f.agents);
  const auto report = validate_solution(g, inst, f.solution);
  EXPECT_TRUE(report.valid) << report.violations.front().describe();
  EXPECT_EQ(report.soc, *f.soc);
  EXPECT_EQ(report.makespan, *f.makespan);

  const auto r = run_cli(
      fmt::format("validate --map {} --scen {} -N {} --solution {}", kWhMap, kWhScen, *f.agents, kWhPlan));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, fmt::format("valid soc={} makespan={}\n", *f.soc, *f.makespan));
}

TEST(CliValidate, CorruptedRealPlanIsRejected) {
  // Put robot 1 on robot 0's cell at step 5: a vertex conflict (and jumps around it).
  std::ifstream in(kWhPlan);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::size_t line = s.find("\n5:") + 3;
  const std::size_t first_end = s.find("),", line) + 2;
  const std::string r0 = s.substr(line, first_end - line);
  const std::size_t second_end = s.find("),", first_end) + 2;
  s.replace(first_end, second_end - first_end, r0);
  TempDir dir("validate-corrupt");
  const std::string plan = dir.file("plan.txt", s);
  const auto r =
      run_cli(fmt::format("validate --map {} --scen {} -N 50 --solution {}", kWhMap, kWhScen, plan));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("vertex conflict at step 5: robots 0 and 1 both at " + r0.substr(0, r0.size() - 1)),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace tracs
