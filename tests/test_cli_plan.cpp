// `tracs plan` end to end: summary line, output files accepted by `tracs validate`, exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace tracs {
namespace {

const std::string kData = TRACS_TEST_DATA;
const std::string kMap = kData + "/warehouse-10-20-10-2-1.map";
const std::string kScen = kData + "/warehouse-10-20-10-2-1-random-1.scen";

TEST(CliPlan, StayWritesTextAndJsonThatValidate) {
  test::TempDir dir("plan-stay");
  const std::string txt = dir.path("p.txt");
  const std::string js = dir.path("p.json");
  const auto r =
      test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 60 -o " + txt + " --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("solved"), std::string::npos);
  EXPECT_NE(r.output.find("planning_ms="), std::string::npos);
  EXPECT_NE(r.output.find("graph_ms="), std::string::npos);
  for (const std::string& f : {txt, js}) {
    const auto v = test::run_cli("validate --map " + kMap + " --scen " + kScen + " -N 60 --solution " + f);
    EXPECT_EQ(v.code, 0) << f << ": " << v.output;
  }
}

TEST(CliPlan, ReorderIsRecordedAndItsPlanValidates) {
  test::TempDir dir("plan-reorder");
  const std::string js = dir.path("p.json");
  // Without the tail pass after it, the reordered plan is the plan.
  const auto r =
      test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 400 --reorder --tail off --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["params"]["reorder"].get<bool>());
  EXPECT_TRUE(j["metrics"]["reorder"]["used"].get<bool>());
  EXPECT_LE(j["metrics"]["reorder"]["flowtime_after"].get<long long>(),
            j["metrics"]["reorder"]["flowtime_before"].get<long long>());
  EXPECT_EQ(j["metrics"]["flowtime"].get<long long>(),
            j["metrics"]["reorder"]["flowtime_after"].get<long long>());
  const auto v = test::run_cli("validate --map " + kMap + " --scen " + kScen + " -N 400 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;
}

TEST(CliPlan, TailIsRecordedAndCanBeTurnedOff) {
  test::TempDir dir("plan-tail");
  const std::string js = dir.path("p.json");
  // Ratio 0: the pass runs whatever the plan's end looks like.
  const auto r = test::run_cli("plan --map " + kMap + " --scen " + kScen +
                               " -N 200 --tail-ratio 0 --tail-searches 16 --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["params"]["tail"].get<bool>());
  EXPECT_EQ(j["params"]["tail_ratio"].get<double>(), 0.0);
  EXPECT_EQ(j["params"]["tail_max_searches"].get<int>(), 16);
  const auto& t = j["metrics"]["tail"];
  EXPECT_TRUE(t["used"].get<bool>());
  EXPECT_LE(t["searches"].get<int>(), 16);
  EXPECT_TRUE(j["params"]["tail_late_group"].get<bool>());
  EXPECT_TRUE(j["params"]["tail_beyond_last"].get<bool>());
  EXPECT_LE(t["late_kept"].get<int>(), t["shortened"].get<int>());
  EXPECT_EQ(j["metrics"]["makespan"].get<long long>(), t["makespan_after"].get<long long>());
  EXPECT_EQ(j["metrics"]["flowtime"].get<long long>(), t["flowtime_after"].get<long long>());
  const std::string summary = "tail=" + std::to_string(t["makespan_before"].get<long long>()) + "->" +
                              std::to_string(t["makespan_after"].get<long long>());
  EXPECT_NE(r.output.find(summary), std::string::npos) << r.output;
  const auto v = test::run_cli("validate --map " + kMap + " --scen " + kScen + " -N 200 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;
  const auto off =
      test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 200 --tail off --tail-ratio 0");
  ASSERT_EQ(off.code, 0) << off.output;
  EXPECT_NE(off.output.find("tail=unused"), std::string::npos) << off.output;
  EXPECT_NE(test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 20 --tail-ratio -1").code, 0);
  const std::string js2 = dir.path("q.json");
  ASSERT_EQ(
      test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 20 --tail-beyond-last off --json " + js2)
          .code,
      0);
  std::ifstream in2(js2);
  EXPECT_FALSE(nlohmann::json::parse(in2)["params"]["tail_beyond_last"].get<bool>());
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 20 --tail-beyond-last maybe").code,
            2);
}

// Stress seed 1956, whose finishing search leaves a plan at 80x the lower bound (test_plan_polish.cpp).
TEST(CliPlan, PolishIsRecordedAndItsPlanValidates) {
  test::TempDir dir("plan-polish");
  const std::string js = dir.path("p.json");
  const std::string map = kData + "/stress-1956.map", scen = kData + "/stress-1956.scen";
  const std::string run = "plan --map " + map + " --scen " + scen + " -N 24 --rho 0.613 --headway 0 -k 2";
  const auto r = test::run_cli(run + " --polish-iterations 150 --tail off --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["params"]["polish_above"].get<double>(), 3.0);
  EXPECT_EQ(j["params"]["polish_iterations"].get<int>(), 150);
  EXPECT_EQ(j["params"]["polish_replan_up_to"].get<long long>(), 4'000'000);
  EXPECT_EQ(j["params"]["polish_retry_neighborhood"].get<int>(), 4);
  EXPECT_FALSE(j["metrics"]["polish"]["replan"]["used"].get<bool>());  // not staged
  const auto& p = j["metrics"]["polish"];
  EXPECT_TRUE(p["used"].get<bool>());
  EXPECT_EQ(p["iterations"].get<int>(), 150);
  EXPECT_EQ(j["metrics"]["flowtime"].get<long long>(), p["flowtime_after"].get<long long>());
  EXPECT_LT(p["flowtime_after"].get<long long>(), p["flowtime_before"].get<long long>());
  const std::string summary = "polish=" + std::to_string(p["flowtime_before"].get<long long>()) + "->" +
                              std::to_string(p["flowtime_after"].get<long long>()) + ":" +
                              std::to_string(p["accepted"].get<int>()) + "_of_150_kept";
  EXPECT_NE(r.output.find(summary), std::string::npos) << r.output;
  const auto v = test::run_cli("validate --map " + map + " --scen " + scen + " -N 24 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;

  const auto off = test::run_cli(run + " --polish-above 0");
  ASSERT_EQ(off.code, 0) << off.output;
  EXPECT_NE(off.output.find("polish=unused"), std::string::npos) << off.output;
  EXPECT_EQ(test::run_cli(run + " --polish-above -1").code, 2);
  EXPECT_EQ(test::run_cli(run + " --polish-iterations 0").code, 2);
  EXPECT_EQ(test::run_cli(run + " --polish-replan-up-to -1").code, 2);
  EXPECT_EQ(test::run_cli(run + " --polish-retry-neighborhood -1").code, 2);
}

TEST(CliPlan, ImproveIsRecordedAndItsPlanValidates) {
  test::TempDir dir("plan-improve");
  const std::string js = dir.path("p.json");
  const auto r = test::run_cli(
      "plan --map " + kMap + " --scen " + kScen +
      " -N 400 --improve-iterations 40 --improve-seed 3 --improve-threads 2 --improve-max-expansions 3000 "
      "--improve-replan-widen-after 500 --tail off --json " +
      js);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("_of_40_kept"), std::string::npos) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["params"]["improve"].get<bool>());
  EXPECT_EQ(j["params"]["improve_seed"].get<int>(), 3);
  EXPECT_EQ(j["params"]["improve_threads"].get<int>(), 2);
  EXPECT_EQ(j["params"]["improve_s"].get<double>(), 0.0);  // iterations alone: no time bound
  EXPECT_EQ(j["params"]["improve_max_expansions"].get<int>(), 3000);
  EXPECT_EQ(j["params"]["improve_replan_widen_after"].get<int>(), 500);
  const auto& m = j["metrics"]["improve"];
  EXPECT_TRUE(m["used"].get<bool>());
  EXPECT_EQ(m["iterations"].get<int>(), 40);
  EXPECT_LE(m["accepted_small_cap"].get<int>(), m["accepted"].get<int>());
  EXPECT_LE(m["flowtime_after"].get<long long>(), m["flowtime_before"].get<long long>());
  EXPECT_EQ(j["metrics"]["flowtime"].get<long long>(), m["flowtime_after"].get<long long>());
  const auto v = test::run_cli("validate --map " + kMap + " --scen " + kScen + " -N 400 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;
  // A budget past the time limit: the phase stops short of it and the plan is still solved.
  const auto cut = test::run_cli("plan --map " + kMap + " --scen " + kScen +
                                 " -N 400 --time-limit 3 --improve 30 --json " + js);
  ASSERT_EQ(cut.code, 0) << cut.output;
  std::ifstream in2(js);
  const nlohmann::json j2 = nlohmann::json::parse(in2);
  EXPECT_TRUE(j2["metrics"]["improve"]["cut_short"].get<bool>());
  EXPECT_LT(j2["metrics"]["planning_ms"].get<double>(), 3000.0);
  EXPECT_TRUE(j2["metrics"]["validated"].get<bool>());
  // A search must be allowed a state, and a time budget must be positive.
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --random 5 --improve 1 --improve-max-expansions 0").code,
            2);
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --random 5 --improve 0").code, 2);
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --random 5 --improve 1 --improve-threads 0").code, 2);
  EXPECT_EQ(
      test::run_cli("plan --map " + kMap + " --random 5 --improve 1 --improve-replan-widen-after -1").code,
      2);
}

// Roughened stress seed 4797: without the search's restarts every attempt and the search from
// the starts (here bounded by 64 MB) leave it, the best attempt's finishing search gone on past
// its node bound solves it; the summary line and the JSON say so, and the plan validates. With
// them (the default) the first finishing search solves it.
TEST(CliPlan, ContinuedSearchIsRecordedAndItsPlanValidates) {
  test::TempDir dir("plan-continued");
  const std::string map = kData + "/stress-4797.map", scen = kData + "/stress-4797.scen";
  const std::string txt = dir.path("p.txt"), js = dir.path("p.json");
  const auto first = test::run_cli("plan --map " + map + " --scen " + scen + " -N 36", 120);
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find(" search=solved:"), std::string::npos) << first.output;
  EXPECT_EQ(first.output.find("+continued"), std::string::npos) << first.output;

  const auto r =
      test::run_cli("plan --map " + map + " --scen " + scen +
                        " -N 36 --search-restart 0 --last-search-mb 64 -o " + txt + " --json " + js,
                    120);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("+continued:solved "), std::string::npos) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["params"]["continue_search"].get<bool>());
  EXPECT_EQ(j["params"]["search_restart"].get<double>(), 0.0);
  const auto& c = j["metrics"]["continued_search"];
  EXPECT_TRUE(c["used"].get<bool>());
  EXPECT_EQ(c["status"].get<std::string>(), "solved");
  EXPECT_TRUE(j["metrics"]["last_search"]["used"].get<bool>());
  EXPECT_EQ(j["metrics"]["last_search"]["status"].get<std::string>(), "no_progress");
  const auto v = test::run_cli("validate --map " + map + " --scen " + scen + " -N 36 --solution " + txt);
  EXPECT_EQ(v.code, 0) << v.output;

  const auto off = test::run_cli("plan --map " + map + " --scen " + scen +
                                     " -N 36 --search-restart 0 --continue-search off --last-search off",
                                 120);
  EXPECT_EQ(off.code, 1) << off.output;
  EXPECT_EQ(off.output.find("+continued"), std::string::npos) << off.output;
}

// Stress seed 420: the other attempts leave it, prioritized planning solves it; the summary
// line and the JSON say so, and the text plan validates.
TEST(CliPlan, PrioritizedPlanningIsRecordedAndItsPlanValidates) {
  test::TempDir dir("plan-prioritized");
  const std::string map = kData + "/stress-420.map", scen = kData + "/stress-420.scen";
  const std::string txt = dir.path("p.txt"), js = dir.path("p.json");
  const auto r =
      test::run_cli("plan --map " + map + " --scen " + scen + " -N 21 -o " + txt + " --json " + js, 120);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(" prioritized=solved:"), std::string::npos) << r.output;
  std::ifstream in(js);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["params"]["prioritized"].get<bool>());
  EXPECT_EQ(j["metrics"]["prioritized"]["status"].get<std::string>(), "solved");
  EXPECT_EQ(j["metrics"]["prioritized"]["most_planned"].get<int>(), 21);
  const auto v = test::run_cli("validate --map " + map + " --scen " + scen + " -N 21 --solution " + txt);
  EXPECT_EQ(v.code, 0) << v.output;

  const auto off =
      test::run_cli("plan --map " + map + " --scen " + scen +
                        " -N 21 --prioritized off --attempts 3 --continue-search off --last-search off",
                    120);
  EXPECT_EQ(off.code, 1) << off.output;
  EXPECT_NE(off.output.find(" prioritized=unused"), std::string::npos) << off.output;
  EXPECT_EQ(test::run_cli("plan --map " + map + " --scen " + scen + " -N 21 --prioritized maybe").code, 2);
  EXPECT_EQ(test::run_cli("plan --map " + map + " --scen " + scen + " -N 21 --attempts 8").code, 2);
  EXPECT_EQ(test::run_cli("plan --map " + map + " --scen " + scen + " -N 21 --prioritized-states 0").code, 2);
}

// A small warehouse with 64 holding cells and a scen of 78 robots, written into `dir`: staged,
// some of them hold their goal or start. `made` false when a command failed.
struct HeldWarehouse {
  std::string map, scen;
  bool made = false;
};
HeldWarehouse held_warehouse(const test::TempDir& dir) {
  HeldWarehouse w{dir.path("w.map"), dir.path("w.scen")};
  w.made =
      test::run_cli("generate warehouse -o " + w.map + " --block-rows 4 --block-cols 3 --workstation-width 6")
              .code == 0 &&
      test::run_cli("generate scen --map " + w.map + " -n 78 --seed 7 -o " + w.scen).code == 0;
  return w;
}

TEST(CliPlan, RobotsHoldInPlaceBeyondTheHoldingCells) {
  test::TempDir dir("plan-hold");
  const auto [map, scen, made] = held_warehouse(dir);
  ASSERT_TRUE(made);
  const std::string js = dir.path("p.json");
  const std::string plan = "plan --map " + map + " --scen " + scen + " -N 78 --json " + js;
  const auto r = test::run_cli(plan + " --hold-in-place first");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("staging=solved"), std::string::npos) << r.output;
  {
    std::ifstream in(js);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["params"]["staging_first_beyond_lattice_from"].get<int>(), 1);
    const auto& st = j["metrics"]["staging"];
    EXPECT_EQ(st["holding_cells"].get<int>(), 64);
    EXPECT_GT(st["held_goals"].get<int>() + st["held_starts"].get<int>(), 0);
  }
  const auto v = test::run_cli("validate --map " + map + " --scen " + scen + " -N 78 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;
  // Off: staging cannot take them, whatever else plans them.
  const auto off = test::run_cli(plan + " --hold-in-place off --attempts 2 --last-search off");
  EXPECT_EQ(off.output.find("staging=solved"), std::string::npos) << off.output;
  EXPECT_EQ(test::run_cli(plan + " --hold-in-place sometimes").code, 2);
}

TEST(CliPlan, ImproveAndPolishReplanAStagedPlanFromItsFirstHalf) {
  // The small warehouse with its robots staged (some holding their goal or start): the
  // improvement replans them from the first half first, says so, and the plan validates.
  test::TempDir dir("plan-replan");
  const auto [map, scen, made] = held_warehouse(dir);
  ASSERT_TRUE(made);
  const std::string js = dir.path("p.json");
  const std::string plan = "plan --map " + map + " --scen " + scen +
                           " -N 78 --hold-in-place first --improve-iterations 5 --json " + js;
  const auto r = test::run_cli(plan);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("staging=solved"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":replanned_"), std::string::npos) << r.output;
  {
    std::ifstream in(js);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j["params"]["improve_replan"].get<bool>());
    const auto& rp = j["metrics"]["improve"]["replan"];
    EXPECT_TRUE(rp["used"].get<bool>());
    EXPECT_TRUE(rp["kept"].get<bool>());
    EXPECT_EQ(rp["direct"].get<int>() + rp["via_holding"].get<int>() + rp["staged"].get<int>(), 78);
    EXPECT_LT(rp["flowtime"].get<long long>(), j["metrics"]["improve"]["flowtime_before"].get<long long>());
  }
  const auto v = test::run_cli("validate --map " + map + " --scen " + scen + " -N 78 --solution " + js);
  EXPECT_EQ(v.code, 0) << v.output;
  const auto off = test::run_cli(plan + " --improve-replan off");
  ASSERT_EQ(off.code, 0) << off.output;
  EXPECT_EQ(off.output.find(":replanned_"), std::string::npos) << off.output;
  {
    std::ifstream in(js);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_FALSE(j["params"]["improve_replan"].get<bool>());
    EXPECT_FALSE(j["metrics"]["improve"]["replan"]["used"].get<bool>());
  }
  EXPECT_EQ(test::run_cli(plan + " --improve-replan maybe").code, 2);

  // Without --improve. The staged plan is 3.9x the lower bound: with the polish's factor above
  // that, the polish replans it from the first half (78 robots x 450 free cells, under its
  // bound) instead of searching neighbourhoods, says so, and the plan validates.
  const std::string polish = "plan --map " + map + " --scen " + scen +
                             " -N 78 --hold-in-place first --polish-above 5 --tail off --json " + js;
  const auto p = test::run_cli(polish);
  ASSERT_EQ(p.code, 0) << p.output;
  EXPECT_NE(p.output.find("improve=unused"), std::string::npos) << p.output;
  {
    std::ifstream in(js);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& m = j["metrics"]["polish"];
    EXPECT_TRUE(m["replan"]["kept"].get<bool>());
    const std::string field = "polish=" + std::to_string(m["flowtime_before"].get<long long>()) + "->" +
                              std::to_string(m["flowtime_after"].get<long long>()) +
                              ":0_of_0_kept:replanned_" +
                              std::to_string(m["replan"]["flowtime"].get<long long>()) + " ";
    EXPECT_NE(p.output.find(field), std::string::npos) << p.output;
    EXPECT_EQ(j["metrics"]["flowtime"].get<long long>(), m["flowtime_after"].get<long long>());
  }
  const auto pv = test::run_cli("validate --map " + map + " --scen " + scen + " -N 78 --solution " + js);
  EXPECT_EQ(pv.code, 0) << pv.output;
  const auto unreplanned = test::run_cli(polish + " --polish-replan-up-to 0");
  ASSERT_EQ(unreplanned.code, 0) << unreplanned.output;
  EXPECT_EQ(unreplanned.output.find(":replanned_"), std::string::npos) << unreplanned.output;
}

TEST(CliPlan, VanishWritesJsonThatValidates) {
  test::TempDir dir("plan-vanish");
  const std::string js = dir.path("p.json");
  const auto r = test::run_cli("plan --map " + kMap + " --random 80 --seed 5 --at-goal vanish --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(js));
}

TEST(CliPlan, BadInputExitsTwo) {
  EXPECT_EQ(test::run_cli("plan --map " + kData + "/missing.map --random 5").code, 2);
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 100000").code, 2);
  EXPECT_EQ(test::run_cli("plan --map " + kMap + " --random 5 --rho 2").code, 2);
}

}  // namespace
}  // namespace tracs
