// Limits (issue 6): numbers that overflow are clear errors (exit 2), deadlines hold in every
// phase, peak memory is reported, and the metrics' distance search agrees with BFS.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "tracs/graph_builder.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/hybrid_router.hpp"
#include "tracs/input_error.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/peak_memory.hpp"
#include "tracs/planner.hpp"
#include "tracs/rng.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/termination.hpp"

namespace tracs {
namespace {

const std::string kData = TRACS_TEST_DATA;
const std::string kMap = kData + "/warehouse-10-20-10-2-1.map";
const std::string kScen = kData + "/warehouse-10-20-10-2-1-random-1.scen";

// The message of the InputError `f` throws, or "" when it throws none.
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Limits, HugeMapHeaderNumbersAreInputErrors) {
  auto map = [](const std::string& text) {
    std::istringstream in(text);
    return input_error_of([&] { parse_map(in, "m.map"); });
  };
  EXPECT_NE(map("type octile\nheight 99999999999999999999\nwidth 4\nmap\n....\n").find("m.map:2:"),
            std::string::npos);
  EXPECT_NE(map("type octile\nheight 2\nwidth -3\nmap\n").find("m.map:3:"), std::string::npos);
  // Each side within its limit, the product above the cell limit: refused before allocating.
  const std::string big = map("type octile\nheight 1000000\nwidth 1000000\nmap\n....\n");
  EXPECT_NE(big.find("larger than the limit"), std::string::npos) << big;
}

TEST(Limits, ScenCoordinatesBeyondIntAreInputErrors) {
  const Grid grid(2, 2, {1, 1, 1, 1});
  auto scen = [&](const std::string& row) {
    std::istringstream in("version 1\n" + row + "\n");
    return input_error_of([&] { make_instance(grid, parse_scen(in, "s.scen"), 1); });
  };
  EXPECT_NE(scen("0\tm.map\t2\t2\t0\t0\t99999999999\t1\t1").find("s.scen:2: field 'gx'"), std::string::npos);
  EXPECT_NE(scen("0\tm.map\t2\t2\t-2147483649\t0\t1\t1\t1").find("field 'sx'"), std::string::npos);
  EXPECT_NE(scen("0\tm.map\t2\t2\t0\t0\t2147483647\t1\t1").find("outside the 2x2 map"), std::string::npos);
  EXPECT_NE(scen("0\tm.map\t2\t2\t0\t0\t1\t1\t1e400").find("'optimal' is not a number"), std::string::npos);
}

TEST(Limits, PlanCoordinatesAndStepsBeyondIntAreInputErrors) {
  const Grid grid(2, 2, {1, 1, 1, 1});
  const std::string head =
      "agents=1\nmap_file=m.map\nsolver=x\nsolved=1\nsoc=1\nmakespan=1\ncomp_time=1\n"
      "starts=(0,0),\ngoals=(1,1),\nsolution=\n";
  auto plan = [&](const std::string& body) {
    std::istringstream in(head + body);
    return input_error_of([&] { parse_solution(in, "p.txt", grid); });
  };
  EXPECT_NE(plan("0:(0,0),\n1:(99999999999,0),\n").find("p.txt:12:"), std::string::npos);
  EXPECT_NE(plan("99999999999:(0,0),\n").find("p.txt:11:"), std::string::npos);
  EXPECT_NE(plan("0:(0,0),\n1:(2147483647,0),\n").find("outside the 2x2 map"), std::string::npos);
}

TEST(Limits, OverflowingCliNumbersExitTwoWithTheOptionNamed) {
  const std::string plan = "plan --map " + kMap + " --scen " + kScen + " -N 5 ";
  const std::pair<std::string, std::string> cases[] = {
      {"plan --map " + kMap + " --scen " + kScen + " -N 99999999999", "robots asked"},
      {"plan --map " + kMap + " --scen " + kScen + " -N 18446744073709551616", "--agents"},
      {"plan --map " + kMap + " --random 99999999999", "robots asked"},
      {plan + "--seed -1", "--seed"},
      {plan + "--rho 1e400", "--rho"},
      {plan + "--rho nan", "--rho"},
      {plan + "--time-limit 1e400", "--time-limit"},
      {plan + "--time-limit inf", "--time-limit"},
      {plan + "-k 99999999999", "-k"},
      {plan + "--headway 99999999999", "--headway"},
      {plan + "--threads 99999999999", "--threads"},
      {"generate scen --map " + kMap + " -n 5 --seed 99999999999999999999999 -o /dev/null", "--seed"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(Limits, HugeOrOddTimeLimitsMeanNoDeadline) {
  // 1e300 s would overflow the clock's count (UB in the conversion): it means no deadline.
  for (double s : {1e300, std::numeric_limits<double>::quiet_NaN(), 0.0, -1.0}) {
    const Termination t(s, 0);
    EXPECT_FALSE(t.deadline().has_value()) << s;
    EXPECT_FALSE(t.check(1'000'000).has_value()) << s;
  }
  const Termination past(1.0, 0, Termination::Clock::now() - std::chrono::seconds(2));
  EXPECT_TRUE(past.time_up());
  EXPECT_EQ(past.check(0), PlanStatus::kTimeLimit);
  const auto r = test::run_cli("plan --map " + kMap + " --scen " + kScen + " -N 5 --time-limit 1e300");
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(Limits, AShareOfTheTimeLeftMovesOnlyTheDeadline) {
  const auto now = Termination::Clock::now();
  const Termination t(10.0, 77, now - std::chrono::seconds(2));  // 8 s left
  const Termination half = t.share_of_left(0.5, now);
  ASSERT_TRUE(half.deadline().has_value());
  EXPECT_EQ(*half.deadline(), now + std::chrono::seconds(4));
  EXPECT_EQ(half.max_steps(), 77);
  EXPECT_EQ(*t.share_of_left(1.0, now).deadline(), *t.deadline());
  EXPECT_EQ(*t.share_of_left(0.0, now).deadline(), now);
  EXPECT_EQ(*t.share_of_left(std::numeric_limits<double>::quiet_NaN(), now).deadline(), *t.deadline());
  EXPECT_FALSE(Termination(0, 5).share_of_left(0.5).deadline().has_value());  // none stays none
  const Termination past(1.0, 0, now - std::chrono::seconds(2));
  EXPECT_TRUE(past.share_of_left(0.5, now).time_up());
}

TEST(Limits, ExpiredDeadlineInterruptsGraphConstruction) {
  const Grid grid = read_map(kMap);
  const Termination past(1.0, 0, Termination::Clock::now() - std::chrono::seconds(2));
  const BuiltGraph built = build_routing_graph(grid, {}, &past);
  EXPECT_TRUE(built.report.interrupted);
  EXPECT_TRUE(built.graph.junctions().empty());
  const Termination later(3600.0, 0);
  EXPECT_FALSE(build_routing_graph(grid, {}, &later).report.interrupted);
}

TEST(Limits, ExpiredDeadlineStopsRoutingAndSolve) {
  const Grid grid = read_map(kMap);
  const BuiltGraph built = build_routing_graph(grid);
  const Instance inst = random_instance(grid, 200, 3);
  const Termination past(1.0, 0, Termination::Clock::now() - std::chrono::seconds(2));
  HybridRouter router(built.graph, RouterOptions{});
  for (const auto& r : router.route_all(inst.starts, inst.goals, &past)) EXPECT_TRUE(r.empty());

  PlanOptions opt;
  opt.time_limit_s = 1.0;
  opt.clock_start = Termination::Clock::now() - std::chrono::seconds(2);
  const PlanResult res = solve(built, inst, opt);
  EXPECT_EQ(res.status, PlanStatus::kTimeLimit);
  EXPECT_NE(res.message.find("during routing"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("0 of 200 robots routed"), std::string::npos) << res.message;
  EXPECT_TRUE(res.solution.paths.empty());
}

// A deadline that passes while 4 threads route: every route made is whole and valid, the rest
// are empty, and (under TSan, in CI) the workers' shared stop flag is race-free.
TEST(Limits, ThreadedRoutingStopsAtTheDeadline) {
  const Grid grid = read_map(kData + "/warehouse-20-40-10-2-1.map");
  const BuiltGraph built = build_routing_graph(grid);
  const Instance inst = random_instance(grid, 3000, 8);
  HybridRouter router(built.graph, RouterOptions{.threads = 4, .use_table = false});
  const Termination soon(0.02, 0);
  const auto routes = router.route_all(inst.starts, inst.goals, &soon);
  ASSERT_EQ(routes.size(), inst.size());
  std::size_t made = 0;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    if (routes[i].empty()) continue;
    ++made;
    EXPECT_EQ(routes[i].front(), inst.starts[i]);
    EXPECT_EQ(routes[i].back(), inst.goals[i]);
    for (std::size_t t = 1; t < routes[i].size(); ++t) {
      ASSERT_TRUE(built.graph.allows(routes[i][t - 1], routes[i][t]));
    }
  }
}

// Stress seed 1221 (19 robots) is not solved in these few milliseconds without holding in
// place (with it, staging solves it in about 2 ms): wherever the deadline falls, in the attempt
// that is kept as the best or in one that is not, the run ends time_limit, never no_progress,
// says so, and keeps the best attempt's partial plan.
TEST(Limits, ADeadlineInAnAttemptThatIsNotKeptStillEndsTimeLimit) {
  const Grid grid = read_map(kData + "/stress-1221.map");
  const BuiltGraph built = build_routing_graph(grid);
  const Instance inst = make_instance(grid, read_scen(kData + "/stress-1221.scen"), 19);
  for (const double limit : {0.005, 0.01, 0.02, 0.03}) {
    for (const bool last_search : {false, true}) {
      PlanOptions opt;
      opt.time_limit_s = limit;
      opt.last_search = last_search;
      opt.staging.hold_in_place = false;
      const PlanResult res = solve(built, inst, opt);
      EXPECT_EQ(res.status, PlanStatus::kTimeLimit) << limit << " s: " << res.message;
      EXPECT_NE(res.message.find("time_limit"), std::string::npos) << res.message;
      EXPECT_EQ(res.solution.paths.size(), inst.size()) << limit << " s";
    }
  }
}

TEST(Limits, CliTimeLimitEndsWithExitOneAndAStatusLine) {
  test::TempDir dir("limits-tl");
  const std::string js = dir.path("p.json");
  const auto r = test::run_cli("plan --map " + kMap +
                               " --random 300 --seed 2 --time-limit 0.000001"
                               " --json " +
                               js);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("not solved (time_limit)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("s passed during"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(js));  // nothing half-done is written
}

TEST(Limits, PeakMemoryIsInTheJsonMetrics) {
  EXPECT_GT(peak_rss_mb(), 1.0);
  test::TempDir dir("limits-rss");
  const std::string js = dir.path("p.json");
  const auto r = test::run_cli("plan --map " + kMap + " --random 30 --seed 4 --at-goal vanish --json " + js);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(js);
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("metrics"));
  const double mb = j["metrics"].value("peak_rss_mb", 0.0);
  EXPECT_GT(mb, 1.0);
  EXPECT_LT(mb, 4096.0);
  EXPECT_TRUE(j["metrics"].value("distances_complete", false));
}

TEST(Limits, GridDistanceMatchesBfs) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 3 + static_cast<int>(rng.next() % 12);
    const int h = 3 + static_cast<int>(rng.next() % 12);
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w * h));
    for (auto& m : mask) m = (rng.next() % 4) != 0;
    const Grid grid(w, h, std::move(mask));
    GridDistance dist(grid);
    for (Cell a = 0; a < static_cast<Cell>(grid.size()); a += 3) {
      const auto bfs = bfs_distances(grid, a);
      for (Cell b = 0; b < static_cast<Cell>(grid.size()); ++b) {
        const std::int32_t want = grid.is_free(a) ? bfs[b] : kUnreachable;
        ASSERT_EQ(dist(a, b), want) << "trial " << trial << " " << a << "->" << b;
      }
    }
  }
}

}  // namespace
}  // namespace tracs
