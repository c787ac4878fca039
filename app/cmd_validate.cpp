// `tracs validate`: checks a plan (text or JSON) against a map and a scen, independently of
// the planner that made it. Exit 0 valid, 1 invalid, 2 unreadable input.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "tracs/instance.hpp"
#include "tracs/map_io.hpp"
#include "tracs/scen_io.hpp"
#include "tracs/solution_io.hpp"
#include "tracs/validator.hpp"

namespace tracs::cli {

namespace {

struct ValidateArgs {
  std::string map;
  std::string scen;
  std::size_t n = 0;
  std::string solution;
  std::string variant;  // empty: from the file
  std::size_t max_violations = 10;
};

// The header's starts/goals are claims; say so when they disagree with the scen.
void warn_on_header_mismatch(const Grid& grid, const Instance& inst, const SolutionFile& f) {
  auto differs = [&](const std::vector<Point>& claimed, const std::vector<Cell>& actual) {
    if (claimed.empty()) return false;
    if (claimed.size() != actual.size()) return true;
    for (std::size_t i = 0; i < actual.size(); ++i) {
      if (claimed[i] != grid.point(actual[i])) return true;
    }
    return false;
  };
  if (differs(f.starts, inst.starts)) std::cerr << "warning: the file's starts= differ from the scen\n";
  if (differs(f.goals, inst.goals)) std::cerr << "warning: the file's goals= differ from the scen\n";
}

int run_validate(const ValidateArgs& args) {
  const Grid grid = read_map(args.map);
  const Instance inst = make_instance(grid, read_scen(args.scen), args.n);
  SolutionFile file = read_solution(args.solution, grid);
  if (!args.variant.empty()) {
    const auto v = parse_variant(args.variant);
    if (!v) {
      std::cerr << "error: --variant must be stay or vanish, got '" << args.variant << "'\n";
      return kExitBadInput;
    }
    file.solution.variant = *v;
  }
  warn_on_header_mismatch(grid, inst, file);
  ValidationOptions opt;
  opt.max_violations = args.max_violations;
  const ValidationReport report = validate_solution(grid, inst, file.solution, opt);
  if (report.valid) {
    std::cout << fmt::format("valid soc={} makespan={}\n", report.soc, report.makespan);
    if ((file.soc && *file.soc != report.soc) || (file.makespan && *file.makespan != report.makespan)) {
      std::cerr << fmt::format("warning: the file claims soc={} makespan={}\n",
                               file.soc ? std::to_string(*file.soc) : "?",
                               file.makespan ? std::to_string(*file.makespan) : "?");
    }
    return kExitOk;
  }
  std::cout << fmt::format("invalid ({} plan, {} robots): {}{} violation{}\n",
                           to_string(file.solution.variant), inst.size(),
                           report.violations.size() == opt.max_violations ? "first " : "",
                           report.violations.size(), report.violations.size() == 1 ? "" : "s");
  if (!file.meta.solved) std::cout << "  the file says solved=0\n";
  for (const Violation& v : report.violations) {
    std::cout << "  " << v.describe() << '\n';
  }
  return kExitFailed;
}

}  // namespace

void add_validate_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd =
      app.add_subcommand("validate", "Check a plan (lacam3 text or TRACS JSON) against a map and scen");
  cmd->add_option("--map", args->map, "MovingAI .map file")->required();
  cmd->add_option("--scen", args->scen, "MovingAI .scen file (its first N rows are the robots)")->required();
  cmd->add_option("-N,--agents", args->n, "number of robots")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--solution", args->solution, "plan file (format detected by content)")->required();
  cmd->add_option("--variant", args->variant, "stay|vanish (default: the JSON's \"variant\", stay for text)")
      ->check(CLI::IsMember({"stay", "vanish"}));
  cmd->add_option("--max-violations", args->max_violations, "violations to list before stopping (0: all)")
      ->capture_default_str();
  cmd->callback([args, &run] { run = [args] { return run_validate(*args); }; });
}

}  // namespace tracs::cli
