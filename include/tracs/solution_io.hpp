// Solution files (SPEC §4): the text format of the lacam3 planner and the mapf-visualizer, and
// TRACS's JSON format. The reader tells them apart by content (JSON starts with '{').
//
// Text (stay plans only):
//   agents=N / map_file=NAME / solver=NAME / solved=0|1 / soc=S / makespan=M / comp_time=MS
//   starts=(x,y),(x,y),...,   goals=(x,y),...,   solution=
//   t:(x,y),(x,y),...,        one line per step t = 0..makespan, one tuple per robot
// Other `key=value` header lines (lacam3 writes seed=, soc_lb=, sum_of_loss=, checkpoints=, ...)
// are read and ignored.
//
// JSON: {"variant":"stay|vanish","map":"...","agents":[{"id":0,"start":[x,y],"goal":[x,y],
//        "finish":t,"path":[[x,y],...]}],"metrics":{...},"params":{...}}
// where path[t] is the robot's cell at step t for t = 0..finish and path[finish] its last cell.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/instance.hpp"
#include "tracs/solution.hpp"

namespace tracs {

enum class SolutionFormat { kText, kJson };

// What a solution file says besides the paths.
struct SolutionMeta {
  std::string map_file;  // map name as recorded (text: map_file=, JSON: "map")
  std::string solver = "tracs";
  bool solved = true;
  double comp_time_ms = 0.0;
  nlohmann::json metrics = nlohmann::json::object();  // JSON only
  nlohmann::json params = nlohmann::json::object();   // JSON only
};

struct SolutionFile {
  SolutionFormat format = SolutionFormat::kText;
  bool variant_given = false;  // JSON carried a "variant" field
  // Paths as read. A step that the file skips, or a robot missing from a step line, is kNoCell
  // there so that the validator can report it (kMissingStep). The text format gives every robot
  // a path of the same length (the number of steps).
  Solution solution;
  SolutionMeta meta;
  // The header's claims (text: agents=, soc=, makespan=; JSON: metrics.soc / metrics.makespan
  // and the agents' start/goal), empty when absent. Not trusted: the validator recomputes.
  std::optional<std::size_t> agents;
  std::optional<long long> soc;
  std::optional<long long> makespan;
  std::vector<Point> starts;
  std::vector<Point> goals;
};

// Throws InputError(`name:line: ...`) on malformed content and on coordinates outside the
// grid (such a plan is for another map). Blocked cells, bad moves and conflicts are not parse
// errors: they are left to validate_solution().
SolutionFile parse_solution(std::istream& in, const std::string& name, const Grid& grid);
SolutionFile read_solution(const std::filesystem::path& file, const Grid& grid);

// Writes the text format for a stay plan: every step 0..makespan, each robot padded with its
// last cell; soc and makespan in the header as lacam3 computes them (a robot's cost is the
// step after which it never leaves its last cell). Throws std::invalid_argument for a vanish
// plan (write JSON instead) or when the instance and the solution disagree in robot count.
void write_solution_text(std::ostream& out, const Grid& grid, const Instance& inst, const Solution& solution,
                         const SolutionMeta& meta);

// Writes the JSON format. Under stay each path is cut after its robot's cost step (it stays
// there); under vanish the whole path is written. metrics gains "soc" and "makespan" when the
// caller did not set them.
void write_solution_json(std::ostream& out, const Grid& grid, const Instance& inst, const Solution& solution,
                         const SolutionMeta& meta);

}  // namespace tracs
