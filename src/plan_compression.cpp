// Plan compression (plan_compression.hpp).
#include "tracs/plan_compression.hpp"

#include <algorithm>
#include <cstdint>

namespace tracs {
namespace {

// The cell sequences without waits (flat, robot r's from first[r] to first[r + 1]), and the
// entry step of each.
void sequences(const std::vector<std::vector<Cell>>& paths, std::vector<Cell>& cells,
               std::vector<std::int64_t>& entered, std::vector<std::int32_t>& first) {
  first.assign(1, 0);
  for (const auto& p : paths) {
    for (std::size_t t = 0; t < p.size(); ++t) {
      if (t > 0 && p[t] == p[t - 1]) continue;
      cells.push_back(p[t]);
      entered.push_back(static_cast<std::int64_t>(t));
    }
    first.push_back(static_cast<std::int32_t>(cells.size()));
  }
}

}  // namespace

bool compress_plan(std::vector<std::vector<Cell>>& paths) {
  const std::size_t n = paths.size();
  std::vector<Cell> cells;  // node v = robot r's visit of cells[v]
  std::vector<std::int64_t> entered;
  std::vector<std::int32_t> first;
  sequences(paths, cells, entered, first);
  std::vector<std::int32_t> robot(cells.size());
  for (std::size_t r = 0; r < n; ++r) {
    std::fill(robot.begin() + first[r], robot.begin() + first[r + 1], static_cast<std::int32_t>(r));
  }
  // pred[v]: the visit of cells[v] just before v, or -1. Visits sorted by (cell, entry step).
  std::vector<std::int32_t> order(cells.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = static_cast<std::int32_t>(v);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return cells[a] != cells[b] ? cells[a] < cells[b] : entered[a] < entered[b];
  });
  std::vector<std::int32_t> pred(cells.size(), -1);
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (cells[order[k]] == cells[order[k - 1]]) pred[order[k]] = order[k - 1];
  }
  std::size_t makespan = 0;
  for (const auto& p : paths) makespan = std::max(makespan, p.size());
  std::vector<std::int32_t> at(first.begin(), first.end() - 1);  // node each robot stands on
  std::vector<std::vector<Cell>> out(n);
  for (std::size_t r = 0; r < n; ++r) {
    out[r].reserve(paths[r].size());
    out[r].push_back(cells[at[r]]);
  }
  std::vector<std::uint8_t> moves(n, 0);
  std::vector<std::int32_t> waiting;
  const auto gone = [&](std::int32_t v) { return at[robot[v]] > v; };
  // Bounded: a valid plan replays in at most its own makespan.
  for (std::size_t step = 0;; ++step) {
    waiting.clear();
    for (std::size_t r = 0; r < n; ++r) {
      moves[r] = at[r] + 1 < first[r + 1];
      if (moves[r]) waiting.push_back(static_cast<std::int32_t>(r));
    }
    if (waiting.empty()) break;
    if (step >= makespan) return false;
    // The largest set of robots that may move: drop those whose next cell's previous visitor
    // has not left it and is not leaving now (other than into this robot's cell: a swap);
    // repeat until nothing changes (a rotation keeps all its members).
    for (bool changed = true; changed;) {
      changed = false;
      for (std::int32_t r : waiting) {
        if (!moves[r]) continue;
        const std::int32_t p = pred[at[r] + 1];
        if (p < 0 || gone(p)) continue;
        const std::int32_t q = robot[p];
        const bool leaving = at[q] == p && moves[q] && cells[p + 1] != cells[at[r]];
        if (!leaving) {
          moves[r] = 0;
          changed = true;
        }
      }
    }
    bool any = false;
    for (std::int32_t r : waiting) {
      if (moves[r]) {
        ++at[r];
        any = true;
      }
    }
    if (!any) return false;
    for (std::int32_t r : waiting) out[r].push_back(cells[at[r]]);
  }
  for (auto& p : out) {
    while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
  }
  paths = std::move(out);
  return true;
}

}  // namespace tracs
