// Plan compression (plan_compression.hpp).
#include "tracs/plan_compression.hpp"

#include <algorithm>
#include <cstdint>

namespace tracs {
namespace {

// The cell sequences without waits (flat, robot r's from first[r] to first[r + 1]), and the
// entry step of each.
void sequences(const std::vector<std::vector<Cell>>& paths, std::vector<Cell>& cells,
               std::vector<std::int32_t>& entered, std::vector<std::int32_t>& first) {
  first.assign(1, 0);
  std::size_t visits = 0;
  for (const auto& p : paths) {
    for (std::size_t t = 0; t < p.size(); ++t) visits += t == 0 || p[t] != p[t - 1];
  }
  cells.reserve(visits);
  entered.reserve(visits);
  first.reserve(paths.size() + 1);
  for (const auto& p : paths) {
    for (std::size_t t = 0; t < p.size(); ++t) {
      if (t > 0 && p[t] == p[t - 1]) continue;
      cells.push_back(p[t]);
      entered.push_back(static_cast<std::int32_t>(t));
    }
    first.push_back(static_cast<std::int32_t>(cells.size()));
  }
}

}  // namespace

bool compress_plan(std::vector<std::vector<Cell>>& paths) {
  const std::size_t n = paths.size();
  std::vector<Cell> cells;  // node v = robot r's visit of cells[v]
  std::vector<std::int32_t> entered;
  std::vector<std::int32_t> first;
  sequences(paths, cells, entered, first);
  std::vector<std::int32_t> robot(cells.size());
  for (std::size_t r = 0; r < n; ++r) {
    std::fill(robot.begin() + first[r], robot.begin() + first[r + 1], static_cast<std::int32_t>(r));
  }
  std::size_t makespan = 0;
  for (const auto& p : paths) makespan = std::max(makespan, p.size());
  // pred[v]: the visit of cells[v] just before v, or -1: the visits in order of entry step (a
  // counting sort), each after the last one seen of its cell. Two visits of one cell never
  // share an entry step in a valid plan. One sort and a per-cell array instead of two sorts:
  // the arrays here are a few MB at N = 1000, and the replay below reuses `entered`.
  std::vector<std::int32_t> pred(cells.size(), -1);
  {
    std::vector<std::int32_t> count(makespan + 1, 0), order(cells.size());
    for (std::int32_t t : entered) ++count[static_cast<std::size_t>(t) + 1];
    for (std::size_t k = 1; k <= makespan; ++k) count[k] += count[k - 1];
    for (std::size_t v = 0; v < cells.size(); ++v) {
      order[static_cast<std::size_t>(count[static_cast<std::size_t>(entered[v])]++)] =
          static_cast<std::int32_t>(v);
    }
    const Cell top = cells.empty() ? 0 : *std::max_element(cells.begin(), cells.end());
    std::vector<std::int32_t> last(static_cast<std::size_t>(top) + 1, -1);
    for (std::int32_t v : order) {
      pred[v] = last[cells[v]];
      last[cells[v]] = v;
    }
  }
  std::vector<std::int32_t> at(first.begin(), first.end() - 1);  // node each robot stands on
  // The step each node is entered in the replay: a robot's first node at 0, as in the plan;
  // every other one is written before it is read.
  std::vector<std::int32_t> when = std::move(entered);
  std::vector<std::uint8_t> moves(n, 0);
  std::vector<std::int32_t> alive, dropped;  // alive: robots with nodes left, ascending
  for (std::size_t r = 0; r < n; ++r) {
    if (at[r] + 1 < first[r + 1]) alive.push_back(static_cast<std::int32_t>(r));
  }
  // Robots that may move only if robot x does, this step: head[x], then next[...] (-1 ends).
  std::vector<std::int32_t> head(n, -1), next(n, -1);
  const auto gone = [&](std::int32_t v) { return at[robot[v]] > v; };
  // Bounded: a valid plan replays in at most its own makespan.
  for (std::size_t step = 0; !alive.empty(); ++step) {
    if (step >= makespan) return false;
    // The largest set of robots that may move. A robot may not when its next cell's previous
    // visitor has yet to come, stays, or would swap with it; nor when that visitor may not.
    // Dropping runs along those dependencies once; a rotation keeps all its members.
    dropped.clear();
    for (std::int32_t r : alive) {
      moves[r] = 1;
      head[r] = -1;
    }
    for (std::int32_t r : alive) {
      const std::int32_t p = pred[at[r] + 1];
      if (p < 0 || gone(p)) continue;
      const std::int32_t q = robot[p];
      if (at[q] == p && moves[q] && cells[p + 1] != cells[at[r]]) {
        next[r] = head[q];  // r moves only if q does
        head[q] = r;
      } else {
        dropped.push_back(r);
      }
    }
    for (std::int32_t r : dropped) moves[r] = 0;
    while (!dropped.empty()) {
      const std::int32_t x = dropped.back();
      dropped.pop_back();
      for (std::int32_t r = head[x]; r >= 0; r = next[r]) {
        if (moves[r]) {
          moves[r] = 0;
          dropped.push_back(r);
        }
      }
    }
    bool any = false;
    for (std::int32_t r : alive) {
      if (moves[r]) {
        when[++at[r]] = static_cast<std::int32_t>(step) + 1;
        any = true;
      }
    }
    if (!any) return false;
    std::erase_if(alive, [&](std::int32_t r) {
      if (at[r] + 1 < first[r + 1]) return false;
      moves[r] = 0;  // done: no longer a robot others can follow this step
      return true;
    });
  }
  // The paths from the entry steps: each node's cell until the next node is entered.
  std::vector<std::vector<Cell>> out(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::int32_t last = first[r + 1] - 1;
    if (last < first[r]) continue;  // an empty path stays empty
    out[r].resize(static_cast<std::size_t>(when[last]) + 1);
    for (std::int32_t v = first[r]; v <= last; ++v) {
      const std::int32_t until = v == last ? when[last] + 1 : when[v + 1];
      std::fill(out[r].begin() + when[v], out[r].begin() + until, cells[v]);
    }
  }
  paths = std::move(out);
  return true;
}

}  // namespace tracs
