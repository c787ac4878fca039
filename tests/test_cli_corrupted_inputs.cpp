// Randomly corrupted map, scen and plan files through the CLI (issue 6): every run ends with
// exit 0, 1 or 2, never a crash, and within seconds (`timeout` turns a hang into exit 124).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One to four random edits: flip a byte, cut a range, repeat a range, truncate, or splice in
// a number that overflows.
std::string corrupt(std::string text, Rng& rng) {
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng.below(text.size());
    const std::size_t len = 1 + rng.below(std::min<std::size_t>(64, text.size() - at));
    switch (rng.below(5)) {
      case 0:
        text[at] = static_cast<char>(rng.below(256));
        break;
      case 1:
        text.erase(at, len);
        break;
      case 2:
        text.insert(at, text.substr(at, len));
        break;
      case 3:
        text.resize(at);
        break;
      default:
        text.insert(at, "99999999999999999999");
        break;
    }
  }
  return text;
}

struct Inputs {
  std::string map = slurp(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  std::string scen = slurp(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1-random-1.scen");
  std::string plan = slurp(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1-random-1-N50.txt");
};

TEST(CliCorruptedInputs, EveryRunEndsWithExitZeroOneOrTwo) {
  const Inputs in;
  ASSERT_FALSE(in.map.empty());
  ASSERT_FALSE(in.plan.empty());
  test::TempDir dir("corrupt");
  Rng rng(20261215);
  constexpr int kRounds = 12;
  int input_errors = 0;  // exit 2: most corruptions must be caught as bad input
  for (int round = 0; round < kRounds; ++round) {
    for (int which = 0; which < 3; ++which) {
      const std::string map = dir.file("w.map", which == 0 ? corrupt(in.map, rng) : in.map);
      const std::string scen = dir.file("w.scen", which == 1 ? corrupt(in.scen, rng) : in.scen);
      const std::string plan = dir.file("p.txt", which == 2 ? corrupt(in.plan, rng) : in.plan);
      const std::string validate =
          fmt::format("validate --map {} --scen {} -N 50 --solution {}", map, scen, plan);
      auto r = test::run_cli(validate, 20);
      input_errors += r.code == 2;
      EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2)
          << "round " << round << " file " << which << ": exit " << r.code << "\n"
          << r.output;
      if (which < 2) {
        r = test::run_cli(fmt::format("plan --map {} --scen {} -N 20 --time-limit 10", map, scen), 20);
        EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2)
            << "plan, round " << round << " file " << which << ": exit " << r.code << "\n"
            << r.output;
      }
    }
  }
  EXPECT_GE(input_errors, kRounds) << "corrupted files were mostly accepted";
}

}  // namespace
}  // namespace tracs
