#include "tracs/validator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace tracs {

namespace {

std::string xy(Point p) { return fmt::format("({},{})", p.x, p.y); }

// The walk over all robots and steps; one instance per validate_solution() call.
class Checker {
 public:
  Checker(const Grid& grid, const Instance& inst, const Solution& sol, const ValidationOptions& opt)
      : grid_(grid),
        inst_(inst),
        sol_(sol),
        opt_(opt),
        robots_(std::min(inst.size(), sol.paths.size())),
        stay_(sol.variant == Variant::kStay) {}

  void run() {
    if (sol_.paths.size() != inst_.size()) {
      add({ViolationKind::kRobotCount,
           -1,
           static_cast<int>(sol_.paths.size()),
           static_cast<int>(inst_.size()),
           {-1, -1},
           {-1, -1}});
    }
    std::size_t horizon = 0;
    for (std::size_t i = 0; i < robots_; ++i) horizon = std::max(horizon, sol_.paths[i].size());
    check_starts();
    for (int a = 0; a < 2; ++a) {
      stamp_[a].assign(grid_.size(), -1);
      who_[a].assign(grid_.size(), -1);
    }
    for (std::size_t t = 0; t < horizon && !full(); ++t) check_step(static_cast<int>(t));
    check_goals();
  }

  std::vector<Violation> violations;

 private:
  bool full() const { return opt_.max_violations > 0 && violations.size() >= opt_.max_violations; }
  void add(const Violation& v) {
    if (!full()) violations.push_back(v);
  }
  Point where(Cell c) const { return valid_cell(c) ? grid_.point(c) : Point{-1, -1}; }
  bool valid_cell(Cell c) const { return c >= 0 && static_cast<std::size_t>(c) < grid_.size(); }

  // Robot i's cell at step t: kNoCell for a hole, kAbsent when it is not on the floor.
  static constexpr Cell kAbsent = -2;
  Cell at(std::size_t i, int t) const {
    const auto& p = sol_.paths[i];
    if (p.empty()) return kAbsent;
    const auto ut = static_cast<std::size_t>(t);
    if (ut < p.size()) return p[ut];
    return stay_ ? p.back() : kAbsent;
  }
  bool adjacent(Cell a, Cell b) const {
    const Cell d = a > b ? a - b : b - a;
    if (d == grid_.width()) return true;
    return d == 1 && a / grid_.width() == b / grid_.width();
  }

  void check_starts() {
    for (std::size_t i = 0; i < robots_; ++i) {
      const auto& p = sol_.paths[i];
      if (p.empty()) {
        add({ViolationKind::kMissingStep, 0, static_cast<int>(i), -1, {-1, -1}, {-1, -1}});
      } else if (p[0] != kNoCell && p[0] != inst_.starts[i]) {
        add({ViolationKind::kWrongStart, 0, static_cast<int>(i), -1, where(p[0]), where(inst_.starts[i])});
      }
    }
  }

  void check_goals() {
    for (std::size_t i = 0; i < robots_; ++i) {
      const auto& p = sol_.paths[i];
      // Under vanish the robot is gone the step it first reaches its goal.
      const auto early = stay_ || p.empty() ? p.end() : std::find(p.begin(), p.end() - 1, inst_.goals[i]);
      if (early != p.end() && early != p.end() - 1) {
        add({ViolationKind::kPastGoal,
             static_cast<int>(early - p.begin()),
             static_cast<int>(i),
             -1,
             where(inst_.goals[i]),
             {-1, -1}});
      }
      if (!p.empty() && p.back() != kNoCell && p.back() != inst_.goals[i]) {
        add({ViolationKind::kWrongGoal, static_cast<int>(p.size() - 1), static_cast<int>(i), -1,
             where(p.back()), where(inst_.goals[i])});
      }
    }
  }

  void check_step(int t) {
    auto& stamp = stamp_[t & 1];
    auto& who = who_[t & 1];
    const auto& prev_stamp = stamp_[(t + 1) & 1];
    const auto& prev_who = who_[(t + 1) & 1];
    for (std::size_t i = 0; i < robots_ && !full(); ++i) {
      const Cell c = at(i, t);
      if (c == kAbsent) continue;
      const int robot = static_cast<int>(i);
      if (c == kNoCell) {
        add({ViolationKind::kMissingStep, t, robot, -1, {-1, -1}, {-1, -1}});
        continue;
      }
      if (!valid_cell(c) || !grid_.is_free(c)) {
        add({ViolationKind::kBlockedCell, t, robot, -1, where(c), {-1, -1}});
        if (!valid_cell(c)) continue;
      }
      const Cell from = t > 0 ? at(i, t - 1) : kNoCell;
      if (valid_cell(from) && from != c) {
        if (!adjacent(from, c)) {
          add({ViolationKind::kBadMove, t, robot, -1, where(c), where(from)});
        }
        // Swap: the robot that stood on c at t-1 now stands on `from`.
        const int j = prev_stamp[c] == t - 1 ? prev_who[c] : -1;
        if (j > robot && at(static_cast<std::size_t>(j), t) == from) {
          add({ViolationKind::kSwapConflict, t, robot, j, where(c), where(from)});
        }
      }
      if (stamp[c] == t) {
        add({ViolationKind::kVertexConflict, t, who[c], robot, where(c), {-1, -1}});
      } else {
        stamp[c] = t;
        who[c] = robot;
      }
    }
  }

  const Grid& grid_;
  const Instance& inst_;
  const Solution& sol_;
  const ValidationOptions& opt_;
  std::size_t robots_;
  bool stay_;
  // Per-cell stamp (step) and occupant, for this step and the previous one (by parity).
  std::array<std::vector<int>, 2> stamp_;
  std::array<std::vector<int>, 2> who_;
};

}  // namespace

std::string_view to_string(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kRobotCount:
      return "robot_count";
    case ViolationKind::kMissingStep:
      return "missing_step";
    case ViolationKind::kWrongStart:
      return "wrong_start";
    case ViolationKind::kWrongGoal:
      return "wrong_goal";
    case ViolationKind::kBadMove:
      return "bad_move";
    case ViolationKind::kBlockedCell:
      return "blocked_cell";
    case ViolationKind::kVertexConflict:
      return "vertex_conflict";
    case ViolationKind::kSwapConflict:
      return "swap_conflict";
    case ViolationKind::kPastGoal:
      return "past_goal";
  }
  return "unknown";
}

std::string Violation::describe() const {
  switch (kind) {
    case ViolationKind::kRobotCount:
      return fmt::format("robot count: the plan has {} paths, the instance {} robots", robot, other);
    case ViolationKind::kMissingStep:
      return fmt::format("missing step {}: robot {} has no cell", step, robot);
    case ViolationKind::kWrongStart:
      return fmt::format("wrong start: robot {} starts at {}, its start is {}", robot, xy(cell),
                         xy(other_cell));
    case ViolationKind::kWrongGoal:
      return fmt::format("wrong goal: robot {} ends at {} at step {}, its goal is {}", robot, xy(cell), step,
                         xy(other_cell));
    case ViolationKind::kBadMove:
      return fmt::format("bad move at step {}: robot {} jumps from {} to {}", step, robot, xy(other_cell),
                         xy(cell));
    case ViolationKind::kBlockedCell:
      return cell.x < 0 ? fmt::format("blocked cell at step {}: robot {} is outside the map", step, robot)
                        : fmt::format("blocked cell at step {}: robot {} on {}", step, robot, xy(cell));
    case ViolationKind::kVertexConflict:
      return fmt::format("vertex conflict at step {}: robots {} and {} both at {}", step, robot, other,
                         xy(cell));
    case ViolationKind::kSwapConflict:
      return fmt::format("swap conflict at step {}: robots {} and {} swap {} and {}", step, robot, other,
                         xy(other_cell), xy(cell));
    case ViolationKind::kPastGoal:
      return fmt::format(
          "past its goal at step {}: robot {} reaches its goal {} but its path goes on (vanish: it leaves "
          "the floor then)",
          step, robot, xy(cell));
  }
  return "unknown violation";
}

ValidationReport validate_solution(const Grid& grid, const Instance& inst, const Solution& solution,
                                   const ValidationOptions& options) {
  Checker checker(grid, inst, solution, options);
  checker.run();
  ValidationReport report;
  report.violations = std::move(checker.violations);
  report.valid = report.violations.empty();
  // lacam3's cost: the first step from which the robot stays on its goal for good.
  const std::size_t n = std::min(inst.size(), solution.paths.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = solution.paths[i];
    std::size_t c = p.size();
    while (c > 0 && p[c - 1] == inst.goals[i]) --c;
    const long long cost = c == p.size() ? static_cast<long long>(p.size()) : static_cast<long long>(c);
    report.soc += cost;
    report.makespan = std::max(report.makespan, static_cast<int>(cost));
  }
  return report;
}

}  // namespace tracs
