// Inputs that fuzzing produced (tests/data/fuzz/<parser>/) must end in a value or an
// InputError, never in another exception or a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tracs/input_error.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/validator.hpp"

namespace tracs {
namespace {

std::vector<std::filesystem::path> inputs(const char* parser) {
  std::vector<std::filesystem::path> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TRACS_TEST_DATA) + "/fuzz/" + parser)) {
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, MapInputsParseOrFailCleanly) {
  const auto files = inputs("map");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      const Grid g = read_map(f);
      EXPECT_GT(g.size(), 0u);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
    }
  }
}

TEST(FuzzRegressions, ScenInputsParseOrFailCleanly) {
  const Grid grid(4, 3, {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1});
  const auto files = inputs("scen");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      const Scenario s = read_scen(f);
      const Instance inst = make_instance(grid, s, s.rows.size());
      EXPECT_EQ(inst.size(), s.rows.size());
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
    }
  }
}

TEST(FuzzRegressions, SolutionInputsParseAndValidateOrFailCleanly) {
  const Grid grid(4, 3, {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1});
  const Instance inst{{0, 3}, {3, 8}};
  const auto files = inputs("solution");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      const SolutionFile file = read_solution(f, grid);
      const ValidationReport r = validate_solution(grid, inst, file.solution);
      EXPECT_EQ(r.valid, r.violations.empty());
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace tracs
