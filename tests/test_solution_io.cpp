#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/map_io.hpp"
#include "tracs/solution_io.hpp"

namespace tracs {
namespace {

// 4x3:  ....
//       .@..
//       ....
Grid grid() {
  std::istringstream in("type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n");
  return parse_map(in, "g.map");
}

SolutionFile parse(const std::string& text) {
  std::istringstream in(text);
  return parse_solution(in, "p.txt", grid());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Shaped like lacam3's make_log(): extra header keys, its planner message lines, an empty line.
const std::string kLacam3 =
    "agents=2\nmap_file=g.map\nsolver=planner\nsolved=1\nsoc=5\nsoc_lb=5\nmakespan=3\n"
    "makespan_lb=3\nsum_of_loss=5\nsum_of_loss_lb=5\ncomp_time=0.532\nseed=0\n"
    "checkpoints=-1,\ncomp_time_initial_solution=0\ncost_initial_solution=5\n"
    "search_iteration=4\n\nnum_high_level_node=4\n"
    "starts=(0,0),(3,2),\ngoals=(3,0),(2,2),\nsolution=\n"
    "0:(0,0),(3,2),\n1:(1,0),(2,2),\n2:(2,0),(2,2),\n3:(3,0),(2,2),\n";

TEST(SolutionIo, ReadsLacam3Output) {
  const Grid g = grid();
  const SolutionFile f = parse(kLacam3);
  EXPECT_EQ(f.format, SolutionFormat::kText);
  EXPECT_EQ(f.agents, 2u);
  EXPECT_EQ(f.soc, 5);
  EXPECT_EQ(f.makespan, 3);
  EXPECT_EQ(f.meta.map_file, "g.map");
  EXPECT_EQ(f.meta.solver, "planner");
  EXPECT_TRUE(f.meta.solved);
  EXPECT_DOUBLE_EQ(f.meta.comp_time_ms, 0.532);
  EXPECT_EQ(f.starts, (std::vector<Point>{{0, 0}, {3, 2}}));
  EXPECT_EQ(f.goals, (std::vector<Point>{{3, 0}, {2, 2}}));
  EXPECT_EQ(f.solution.variant, Variant::kStay);
  ASSERT_EQ(f.solution.paths.size(), 2u);
  EXPECT_EQ(f.solution.paths[0], (std::vector<Cell>{0, 1, 2, 3}));
  EXPECT_EQ(f.solution.paths[1],
            (std::vector<Cell>{g.cell({3, 2}), g.cell({2, 2}), g.cell({2, 2}), g.cell({2, 2})}));
}

TEST(SolutionIo, CrlfBlanksAndMissingFinalCommaAccepted) {
  const SolutionFile f = parse("\n\nagents=1\r\nsolution=\r\n0: (0,0) \r\n1:(1,0),\r\n");
  ASSERT_EQ(f.solution.paths.size(), 1u);
  EXPECT_EQ(f.solution.paths[0], (std::vector<Cell>{0, 1}));
}

TEST(SolutionIo, SkippedStepsAndShortLinesBecomeHoles) {
  const SolutionFile f = parse("solution=\n0:(0,0),(3,0),\n2:(2,0),(3,0),\n3:(3,1),\n");
  ASSERT_EQ(f.solution.paths.size(), 2u);
  EXPECT_EQ(f.solution.paths[0], (std::vector<Cell>{0, kNoCell, 2, 7}));
  EXPECT_EQ(f.solution.paths[1], (std::vector<Cell>{3, kNoCell, 3, kNoCell}));
  // A robot that first appears late has holes before.
  const SolutionFile g = parse("solution=\n0:(0,0),\n1:(0,0),(3,0),\n");
  EXPECT_EQ(g.solution.paths[1], (std::vector<Cell>{kNoCell, 3}));
}

TEST(SolutionIo, EmptyHeaderValuesAreAbsent) {
  const SolutionFile f = parse("agents=1\nsoc=\nsoc_lb=\nmakespan=-1\ncomp_time=\nsolution=\n0:(0,0),\n");
  EXPECT_FALSE(f.soc);
  EXPECT_EQ(f.makespan, -1);
  EXPECT_DOUBLE_EQ(f.meta.comp_time_ms, 0.0);
}

TEST(SolutionIo, UnsolvedFileWithoutPlan) {
  const SolutionFile f = parse("agents=2\nmap_file=g.map\nsolved=0\nsoc=0\nmakespan=0\n");
  EXPECT_FALSE(f.meta.solved);
  EXPECT_TRUE(f.solution.paths.empty());
  // lacam3 without a solution still writes starts=, goals= and solution=.
  const SolutionFile g = parse("agents=1\nsolved=0\nstarts=(0,0),\ngoals=(3,0),\nsolution=\n");
  EXPECT_FALSE(g.meta.solved);
  EXPECT_TRUE(g.solution.paths.empty());
  EXPECT_EQ(g.goals, (std::vector<Point>{{3, 0}}));
}

TEST(SolutionIo, TextErrors) {
  EXPECT_EQ(error_of(""), "p.txt: empty file");
  EXPECT_EQ(error_of(" \n\n"), "p.txt: empty file");
  EXPECT_EQ(error_of("agents=2\nhello\nsolution=\n"),
            "p.txt:2: expected 'key=value' in the header, got 'hello'");
  EXPECT_EQ(error_of("agents=two\nsolution=\n"),
            "p.txt:1: 'agents=' expects a non-negative integer, got 'two'");
  EXPECT_EQ(error_of("soc=1.5\nsolution=\n"), "p.txt:1: 'soc=' expects an integer, got '1.5'");
  EXPECT_EQ(error_of("agents=-1\nsolution=\n"),
            "p.txt:1: 'agents=' expects a non-negative integer, got '-1'");
  EXPECT_EQ(error_of("solved=yes\nsolution=\n"), "p.txt:1: 'solved=' expects 0 or 1, got 'yes'");
  EXPECT_EQ(error_of("comp_time=fast\nsolution=\n"), "p.txt:1: 'comp_time=' expects a number, got 'fast'");
  EXPECT_EQ(error_of("starts=(0,0),(1\nsolution=\n"), "p.txt:1: expected ',' at 'end of line'");
  EXPECT_EQ(error_of("agents=1\nsolved=1\n"), "p.txt:2: no 'solution=' line: the file holds no plan");
  EXPECT_EQ(error_of("\n\nsolution=\n0:(0,0),\n1:(0,0)x\n"), "p.txt:5: expected '(' at 'x'");
  EXPECT_EQ(error_of("solution=\n0(0,0),\n"), "p.txt:2: expected ':' at '(0,0),'");
  EXPECT_EQ(error_of("solution=\nx:(0,0),\n"), "p.txt:2: expected an integer at 'x:(0,0),'");
  EXPECT_EQ(error_of("solution=\n0:(0,0),\n1:(1,0),\n1:(2,0),\n"), "p.txt:4: step 1 comes after step 1");
  EXPECT_EQ(error_of("solution=\n0:(0,0),\n1:(4,0),\n"), "p.txt:3: robot 0 at (4,0) is outside the 4x3 map");
  EXPECT_EQ(error_of("solution=\n0:(0,0),(0,-1),\n"), "p.txt:2: robot 1 at (0,-1) is outside the 4x3 map");
  EXPECT_EQ(error_of("solution=\n0:(0,0),\n999999:(0,0),\n"),
            "p.txt:3: step 999999 jumps too far after step 0");
}

TEST(SolutionIo, MissingFile) {
  try {
    read_solution("/nonexistent/plan.txt", grid());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/plan.txt: no such file");
  }
}

Instance two_robots(const Grid& g) {
  return Instance{{g.cell({0, 0}), g.cell({3, 2})}, {g.cell({3, 0}), g.cell({2, 2})}};
}

TEST(SolutionIo, WriteTextPadsWithGoalsAndTrimsTrailingWaits) {
  const Grid g = grid();
  Solution s;
  // Robot 0 ends at step 3; robot 1 arrives at step 1 and its trailing waits are redundant.
  s.paths = {
      {0, 1, 2, 3},
      {g.cell({3, 2}), g.cell({2, 2}), g.cell({2, 2}), g.cell({2, 2}), g.cell({2, 2}), g.cell({2, 2})}};
  std::ostringstream out;
  SolutionMeta meta;
  meta.map_file = "g.map";
  meta.comp_time_ms = 12.5;
  write_solution_text(out, g, two_robots(g), s, meta);
  EXPECT_EQ(out.str(),
            "agents=2\nmap_file=g.map\nsolver=tracs\nsolved=1\nsoc=4\nmakespan=3\ncomp_time=12.5\n"
            "starts=(0,0),(3,2),\ngoals=(3,0),(2,2),\nsolution=\n"
            "0:(0,0),(3,2),\n1:(1,0),(2,2),\n2:(2,0),(2,2),\n3:(3,0),(2,2),\n");
  // Round trip.
  std::istringstream in(out.str());
  const SolutionFile f = parse_solution(in, "p.txt", g);
  EXPECT_EQ(f.soc, 4);
  EXPECT_EQ(f.makespan, 3);
  EXPECT_EQ(f.meta.solver, "tracs");
  EXPECT_EQ(f.solution.paths[0], s.paths[0]);
  EXPECT_EQ(f.solution.paths[1], (std::vector<Cell>(s.paths[1].begin(), s.paths[1].begin() + 4)));
  // A robot that leaves its goal and comes back costs up to its last arrival.
  s.paths[1] = {g.cell({3, 2}), g.cell({2, 2}), g.cell({3, 2}), g.cell({3, 2}), g.cell({2, 2})};
  std::ostringstream out2;
  write_solution_text(out2, g, two_robots(g), s, meta);
  EXPECT_NE(out2.str().find("soc=7\nmakespan=4\n"), std::string::npos) << out2.str();
  EXPECT_NE(out2.str().find("\n4:(3,0),(2,2),\n"), std::string::npos) << out2.str();
}

TEST(SolutionIo, WriteTextRejectsVanishAndCountMismatch) {
  const Grid g = grid();
  Solution s;
  s.paths = {{0}, {g.cell({3, 2})}};
  s.variant = Variant::kVanish;
  std::ostringstream out;
  EXPECT_THROW(write_solution_text(out, g, two_robots(g), s, {}), std::invalid_argument);
  s.variant = Variant::kStay;
  s.paths.pop_back();
  EXPECT_THROW(write_solution_text(out, g, two_robots(g), s, {}), std::invalid_argument);
}

TEST(SolutionIo, JsonRoundTripStay) {
  const Grid g = grid();
  Solution s;
  s.paths = {{0, 1, 2, 3, 3}, {g.cell({3, 2}), g.cell({2, 2})}};
  SolutionMeta meta;
  meta.map_file = "g.map";
  meta.metrics = {{"planning_time_ms", 3.5}};
  meta.params = {{"rho", 0.5}, {"k", 3}};
  std::ostringstream out;
  write_solution_json(out, g, two_robots(g), s, meta);
  const auto j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["variant"], "stay");
  EXPECT_EQ(j["map"], "g.map");
  EXPECT_EQ(j["agents"][0]["finish"], 3);
  EXPECT_EQ(j["agents"][0]["path"], nlohmann::json::parse("[[0,0],[1,0],[2,0],[3,0]]"));
  EXPECT_EQ(j["agents"][1]["start"], nlohmann::json::parse("[3,2]"));
  EXPECT_EQ(j["agents"][1]["goal"], nlohmann::json::parse("[2,2]"));
  EXPECT_EQ(j["agents"][1]["finish"], 1);
  EXPECT_EQ(j["metrics"]["soc"], 4);
  EXPECT_EQ(j["metrics"]["makespan"], 3);
  EXPECT_EQ(j["metrics"]["planning_time_ms"], 3.5);
  EXPECT_EQ(j["params"]["k"], 3);

  std::istringstream in(out.str());
  const SolutionFile f = parse_solution(in, "p.json", g);
  EXPECT_EQ(f.format, SolutionFormat::kJson);
  EXPECT_TRUE(f.variant_given);
  EXPECT_EQ(f.solution.variant, Variant::kStay);
  EXPECT_EQ(f.solution.paths[0], (std::vector<Cell>{0, 1, 2, 3}));
  EXPECT_EQ(f.solution.paths[1], s.paths[1]);
  EXPECT_EQ(f.soc, 4);
  EXPECT_EQ(f.makespan, 3);
  EXPECT_EQ(f.starts, (std::vector<Point>{{0, 0}, {3, 2}}));
  EXPECT_EQ(f.meta.params["rho"], 0.5);
}

TEST(SolutionIo, JsonVanishKeepsWholePaths) {
  const Grid g = grid();
  Solution s;
  s.variant = Variant::kVanish;
  s.paths = {{0, 1, 2, 3}, {g.cell({3, 2}), g.cell({3, 2}), g.cell({2, 2})}};
  std::ostringstream out;
  write_solution_json(out, g, two_robots(g), s, {});
  std::istringstream in(out.str());
  const SolutionFile f = parse_solution(in, "p.json", g);
  EXPECT_EQ(f.solution.variant, Variant::kVanish);
  EXPECT_EQ(f.solution.paths, s.paths);
  EXPECT_EQ(f.soc, 5);
  EXPECT_EQ(f.makespan, 3);
}

TEST(SolutionIo, JsonAgentsInAnyOrderAndHoles) {
  const SolutionFile f =
      parse("{\"agents\":[{\"id\":1,\"path\":[[3,0]]},\n{\"id\":0,\"path\":[[0,0],null,[2,0]]}]}");
  EXPECT_FALSE(f.variant_given);
  EXPECT_EQ(f.solution.variant, Variant::kStay);
  EXPECT_EQ(f.solution.paths[0], (std::vector<Cell>{0, kNoCell, 2}));
  EXPECT_EQ(f.solution.paths[1], (std::vector<Cell>{3}));
  EXPECT_TRUE(f.starts.empty());  // no agent states its start
  EXPECT_TRUE(f.goals.empty());
}

TEST(SolutionIo, JsonErrors) {
  EXPECT_EQ(error_of("{\"agents\": [\n  {\"path\": [[0,0]]},\n  {\"path\": [[0,0] [1,0]]}\n]}"),
            "p.txt:3: invalid JSON: syntax error while parsing array - unexpected '['; expected ']'");
  EXPECT_EQ(error_of("\n{\"variant\":\"hover\",\"agents\":[]}"),
            "p.txt:2: /variant: expected \"stay\" or \"vanish\"");
  EXPECT_EQ(error_of("{\"variant\":\"stay\"}"), "p.txt:1: /agents: expected an array of agents");
  EXPECT_EQ(error_of("{\"agents\":[\n{\"path\":[[0,0]]},\n{\"path\":[[0,0],\n[1]]}]}"),
            "p.txt:4: /agents/1/path/1: expected [x, y] with integer coordinates");
  EXPECT_EQ(error_of("{\"agents\":[\n{\"path\":[[0,0],[9,0]]}]}"),
            "p.txt:2: /agents/0/path/1: (9,0) is outside the 4x3 map");
  EXPECT_EQ(error_of("{\"agents\":[\n{\"finish\":2,\n\"path\":[[0,0],[1,0]]}]}"),
            "p.txt:2: /agents/0/finish: finish must be the last path index 1");
  EXPECT_EQ(error_of("{\"agents\":[{\"id\":0,\"path\":[[0,0]]},\n{\"id\":0,\"path\":[[1,0]]}]}"),
            "p.txt:2: /agents/1/id: id 0 given twice");
  EXPECT_EQ(error_of("{\"agents\":[{\"id\":5,\"path\":[[0,0]]}]}"),
            "p.txt:1: /agents/0/id: expected an id in 0..0");
  EXPECT_EQ(error_of("{\"agents\":[{\"id\":0}]}"), "p.txt:1: /agents/0: agent has no \"path\"");
  EXPECT_EQ(error_of("{\"agents\":[{\"path\":[]}]}"),
            "p.txt:1: /agents/0/path: expected a non-empty array of [x, y]");
  EXPECT_EQ(error_of("[1,2]"), "p.txt:1: expected 'key=value' in the header, got '[1,2]'");
}

}  // namespace
}  // namespace tracs
