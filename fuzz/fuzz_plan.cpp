// The whole planner on tiny maps: bytes become a grid of at most 8x8 cells, up to 6 robots
// with distinct free starts and goals, and the planner's options (variant, rho, headway, k,
// radius, scheduler switches). solve() must return (never crash, never hang: a step limit
// bounds it), a plan it calls solved must pass the independent validator, and an unsolved
// plan must still be collision-free (only its goals may be missed).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracs/graph_builder.hpp"
#include "tracs/planner.hpp"
#include "tracs/validator.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t next() { return i_ < n_ ? d_[i_++] : 0; }
  bool empty() const { return i_ >= n_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t i_ = 0;
};

// Picks the `pick`-th free cell not yet used (wrapping), or kNoCell when none is left.
tracs::Cell pick_free(const tracs::Grid& g, std::vector<bool>& used, std::uint8_t pick) {
  std::vector<tracs::Cell> cand;
  for (tracs::Cell c = 0; c < static_cast<tracs::Cell>(g.size()); ++c) {
    if (g.is_free(c) && !used[c]) cand.push_back(c);
  }
  if (cand.empty()) return tracs::kNoCell;
  const tracs::Cell c = cand[pick % cand.size()];
  used[c] = true;
  return c;
}

bool only_goal_misses(const tracs::ValidationReport& r) {
  for (const auto& v : r.violations) {
    if (v.kind != tracs::ViolationKind::kWrongGoal) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  Bytes in(data, size);
  const int w = 2 + in.next() % 7;
  const int h = 1 + in.next() % 8;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w * h));
  for (std::size_t c = 0; c < mask.size(); c += 8) {
    const std::uint8_t bits = in.next();
    for (std::size_t b = 0; b < 8 && c + b < mask.size(); ++b) mask[c + b] = (bits >> b) & 1;
  }
  const tracs::Grid grid(w, h, std::move(mask));
  const std::size_t robots = 1 + in.next() % 6;
  tracs::Instance inst;
  std::vector<bool> used_s(grid.size()), used_g(grid.size());
  for (std::size_t r = 0; r < robots; ++r) {
    const tracs::Cell s = pick_free(grid, used_s, in.next());
    const tracs::Cell g = pick_free(grid, used_g, in.next());
    if (s == tracs::kNoCell || g == tracs::kNoCell) break;
    inst.starts.push_back(s);
    inst.goals.push_back(g);
  }
  if (inst.size() == 0) return 0;

  tracs::PlanOptions opt;
  const std::uint8_t flags = in.next();
  opt.variant = (flags & 1) ? tracs::Variant::kVanish : tracs::Variant::kStay;
  opt.avoid_goals = !(flags & 2);
  opt.scheduler.detours = !(flags & 4);
  opt.scheduler.parking_order = !(flags & 8);
  opt.router.use_table = (flags & 16) != 0;
  opt.reorder = (flags & 32) != 0;
  opt.improve = (flags & 64) != 0;
  opt.improvement.time_s = 0;  // bounded by iterations: a fuzz run is deterministic
  opt.improvement.iterations = 20;
  opt.improvement.threads = (flags & 128) ? 2 : 1;  // its parallel rounds (the same plan for a seed)
  opt.rho = 0.1 + 0.9 * (in.next() / 255.0);
  opt.headway = in.next() % 4;
  opt.router.k = 1 + in.next() % 4;
  opt.router.radius = in.next() % 16;
  opt.time_limit_s = 5;  // the step limit (64 x (w + h) + 1000) ends runs long before this
  opt.validate = false;  // checked below, independently
  // Keep each run short on these tiny maps: the configuration search's cost grows faster than
  // its node count (20,000 nodes on a full 4x4 ring took 5 s under the sanitizers).
  opt.lacam.max_nodes = 1000;
  // The last search from the starts has no node bound, only its own memory bound and time: a
  // small memory bound keeps it well inside the time limit, so that kTimeLimit still means a
  // hang (with its default of 1024 MB an 8x5 input ran into the 5 s:
  // corpus/plan/last-search-memory-8x5.bin).
  opt.lacam.max_memory_mb = 2;
  opt.last_search_memory_mb = 2;

  const tracs::BuiltGraph built = tracs::build_routing_graph(grid);
  const tracs::PlanResult res = tracs::solve(built, inst, opt);
  if (res.status == tracs::PlanStatus::kTimeLimit) __builtin_trap();  // a hang in the making
  if (res.solution.paths.empty()) return 0;                           // e.g. no route: nothing was scheduled
  tracs::ValidationOptions vo;
  vo.max_violations = 0;
  const tracs::ValidationReport rep = tracs::validate_solution(grid, inst, res.solution, vo);
  if (res.status == tracs::PlanStatus::kSolved && !rep.valid) __builtin_trap();
  if (!rep.valid && !only_goal_misses(rep)) __builtin_trap();
  return 0;
}
