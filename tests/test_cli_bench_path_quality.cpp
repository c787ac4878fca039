// `tracs bench path-quality`: output files, their columns, reproducibility, bad arguments.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_run.hpp"

namespace tracs {
namespace {

using test::run_cli;
using test::TempDir;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

TEST(CliBenchPathQuality, WritesPairsSummaryAndFigure) {
  TempDir dir("path-quality");
  const std::string out = dir.path("a");
  const auto r = run_cli("bench path-quality --preset 81x125 --pairs 15 --seed 3 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = lines_of(out + "/summary.csv");
  ASSERT_EQ(summary.size(), 5u);
  EXPECT_EQ(summary[0], "bucket,count,mean,median,p5,p95");
  const char* buckets[] = {"0-20", "20-50", "50-100", "100+"};
  for (int b = 0; b < 4; ++b) {
    const auto f = split(summary[b + 1]);
    ASSERT_EQ(f.size(), 6u);
    EXPECT_EQ(f[0], buckets[b]);
    EXPECT_EQ(f[1], "15");
    EXPECT_GE(std::stod(f[4]), 1.0);              // p5: no route beats the grid optimum
    EXPECT_LE(std::stod(f[4]), std::stod(f[3]));  // p5 <= median
    EXPECT_LE(std::stod(f[3]), std::stod(f[5]));  // median <= p95
  }
  const auto pairs = lines_of(out + "/pairs.csv");
  ASSERT_EQ(pairs.size(), 61u);
  EXPECT_EQ(pairs[0], "start_x,start_y,goal_x,goal_y,bfs_distance,route_length,ratio,bucket");
  for (std::size_t i = 1; i < pairs.size(); ++i) {
    const auto f = split(pairs[i]);
    ASSERT_EQ(f.size(), 8u);
    EXPECT_GE(std::stoi(f[5]), std::stoi(f[4])) << pairs[i];
  }
  const auto md = lines_of(out + "/summary.md");
  ASSERT_GE(md.size(), 8u);
  EXPECT_NE(std::find(md.begin(), md.end(), "| bucket | count | mean | median | p5 | p95 |"), md.end());
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0) {
    std::ifstream png(out + "/path_quality.png", std::ios::binary);
    std::string magic(8, '\0');
    png.read(magic.data(), 8);
    EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  }
  // The same seed samples the same pairs and routes them the same way (no figure this time:
  // a missing interpreter only costs the PNG, with a warning).
  const std::string again = dir.path("b");
  ::setenv("TRACS_PYTHON", "/bin/false", 1);
  const auto r2 =
      run_cli("bench path-quality --preset 81x125 --pairs 15 --seed 3 --threads 2 --out " + again);
  ::unsetenv("TRACS_PYTHON");
  ASSERT_EQ(r2.code, 0) << r2.output;
  EXPECT_EQ(lines_of(again + "/pairs.csv"), pairs);
  EXPECT_FALSE(std::filesystem::exists(again + "/path_quality.png"));
}

TEST(CliBenchPathQuality, RejectsBadArguments) {
  TempDir dir("path-quality-bad");
  EXPECT_EQ(run_cli("bench path-quality --pairs 5 --out " + dir.path("x")).code, 2);
  EXPECT_EQ(run_cli("bench path-quality --preset 81x125 --map " TRACS_TEST_DATA
                    "/warehouse-10-20-10-2-1.map --out " +
                    dir.path("x"))
                .code,
            2);
  const auto r = run_cli("bench path-quality --preset nope --out " + dir.path("x"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown warehouse preset 'nope'"), std::string::npos) << r.output;
  EXPECT_EQ(run_cli("bench path-quality --map /nonexistent.map --out " + dir.path("x")).code, 2);
  EXPECT_EQ(run_cli("bench path-quality --preset 81x125 --pairs 0 --out " + dir.path("x")).code, 2);
}

}  // namespace
}  // namespace tracs
