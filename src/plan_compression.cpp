// Plan compression (plan_compression.hpp) and the replay's pieces (visit_replay.hpp).
#include "tracs/plan_compression.hpp"

#include <algorithm>
#include <cstdint>

#include "visit_replay.hpp"

namespace tracs {
namespace replay_detail {

Visits visits_of(const std::vector<std::vector<Cell>>& paths) {
  Visits vs;
  vs.first.assign(1, 0);
  std::size_t count = 0;
  for (const auto& p : paths) {
    vs.makespan = std::max(vs.makespan, p.size());
    for (std::size_t t = 0; t < p.size(); ++t) count += t == 0 || p[t] != p[t - 1];
  }
  vs.cells.reserve(count);
  vs.entered.reserve(count);
  vs.robot.reserve(count);
  vs.first.reserve(paths.size() + 1);
  for (std::size_t r = 0; r < paths.size(); ++r) {
    const auto& p = paths[r];
    for (std::size_t t = 0; t < p.size(); ++t) {
      if (t > 0 && p[t] == p[t - 1]) continue;
      vs.cells.push_back(p[t]);
      vs.entered.push_back(static_cast<std::int32_t>(t));
      vs.robot.push_back(static_cast<std::int32_t>(r));
    }
    vs.first.push_back(static_cast<std::int32_t>(vs.cells.size()));
  }
  return vs;
}

// The visits in order of entry step (a counting sort), each after the last one seen of its
// cell. Two visits of one cell never share an entry step in a valid plan. One sort and a
// per-cell array: the arrays here are a few MB at N = 1000.
std::vector<std::int32_t> plan_order(const Visits& vs) {
  std::vector<std::int32_t> pred(vs.cells.size(), -1);
  std::vector<std::int32_t> count(vs.makespan + 1, 0), order(vs.cells.size());
  for (std::int32_t t : vs.entered) ++count[static_cast<std::size_t>(t) + 1];
  for (std::size_t k = 1; k <= vs.makespan; ++k) count[k] += count[k - 1];
  for (std::size_t v = 0; v < vs.cells.size(); ++v) {
    order[static_cast<std::size_t>(count[static_cast<std::size_t>(vs.entered[v])]++)] =
        static_cast<std::int32_t>(v);
  }
  const Cell top = vs.cells.empty() ? 0 : *std::max_element(vs.cells.begin(), vs.cells.end());
  std::vector<std::int32_t> last(static_cast<std::size_t>(top) + 1, -1);
  for (std::int32_t v : order) {
    pred[v] = last[vs.cells[v]];
    last[vs.cells[v]] = v;
  }
  return pred;
}

std::vector<std::vector<Cell>> paths_from(const Visits& vs, const std::vector<std::int32_t>& when) {
  const std::size_t n = vs.first.size() - 1;
  std::vector<std::vector<Cell>> out(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::int32_t last = vs.first[r + 1] - 1;
    if (last < vs.first[r]) continue;  // an empty path stays empty
    out[r].resize(static_cast<std::size_t>(when[last]) + 1);
    for (std::int32_t v = vs.first[r]; v <= last; ++v) {
      const std::int32_t until = v == last ? when[last] + 1 : when[v + 1];
      std::fill(out[r].begin() + when[v], out[r].begin() + until, vs.cells[v]);
    }
  }
  return out;
}

}  // namespace replay_detail

bool compress_plan(std::vector<std::vector<Cell>>& paths) {
  using namespace replay_detail;
  Visits vs = visits_of(paths);
  const std::vector<std::int32_t> pred = plan_order(vs);
  std::vector<std::int32_t> at, when;
  // Bounded: a valid plan replays in at most its own makespan.
  const bool done = replay(
      vs, [&](std::int32_t v) { return pred[v]; }, [](std::size_t, const std::vector<std::int32_t>&) {},
      vs.makespan, at, when);
  if (!done) return false;
  paths = paths_from(vs, when);
  return true;
}

}  // namespace tracs
