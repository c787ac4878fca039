// Plan compression (plan_compression.hpp).
#include "tracs/plan_compression.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace tracs {
namespace {

struct Visit {
  std::int64_t time;  // step the robot entered the cell (0 for its start)
  std::int32_t robot;
  std::int32_t index;  // position in the robot's cell sequence
};

// The cell sequences without waits, and the entry step of each of their cells.
void sequences(const std::vector<std::vector<Cell>>& paths, std::vector<std::vector<Cell>>& cells,
               std::vector<std::vector<std::int64_t>>& entered) {
  cells.assign(paths.size(), {});
  entered.assign(paths.size(), {});
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t t = 0; t < paths[i].size(); ++t) {
      if (t > 0 && paths[i][t] == paths[i][t - 1]) continue;
      cells[i].push_back(paths[i][t]);
      entered[i].push_back(static_cast<std::int64_t>(t));
    }
  }
}

}  // namespace

bool compress_plan(std::vector<std::vector<Cell>>& paths) {
  const std::size_t n = paths.size();
  std::vector<std::vector<Cell>> cells;
  std::vector<std::vector<std::int64_t>> entered;
  sequences(paths, cells, entered);
  // pred[i][j]: the visit of cells[i][j] just before robot i's (robot, index), or robot -1.
  std::unordered_map<Cell, std::vector<Visit>> visits;
  std::size_t makespan = 0;
  for (std::size_t i = 0; i < n; ++i) {
    makespan = std::max(makespan, paths[i].size());
    for (std::size_t j = 0; j < cells[i].size(); ++j) {
      visits[cells[i][j]].push_back(
          {entered[i][j], static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
    }
  }
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> pred(n);
  for (std::size_t i = 0; i < n; ++i) pred[i].assign(cells[i].size(), {-1, -1});
  for (auto& [cell, list] : visits) {
    std::sort(list.begin(), list.end(), [](const Visit& a, const Visit& b) { return a.time < b.time; });
    for (std::size_t k = 1; k < list.size(); ++k) {
      pred[list[k].robot][list[k].index] = {list[k - 1].robot, list[k - 1].index};
    }
  }
  std::vector<std::int32_t> at(n, 0);  // index of the cell each robot stands on
  std::vector<std::vector<Cell>> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i].push_back(cells[i][0]);
  std::vector<std::uint8_t> moves(n, 0);
  std::vector<std::int32_t> waiting;
  // Bounded: a valid plan replays in at most its own makespan.
  for (std::size_t step = 0;; ++step) {
    waiting.clear();
    for (std::size_t i = 0; i < n; ++i) {
      moves[i] = at[i] + 1 < static_cast<std::int32_t>(cells[i].size());
      if (moves[i]) waiting.push_back(static_cast<std::int32_t>(i));
    }
    if (waiting.empty()) break;
    if (step >= makespan) return false;
    // The largest set of robots that may move: drop those whose next cell's previous visitor
    // has not left it and is not leaving now; repeat until nothing changes (a rotation keeps
    // all its members).
    for (bool changed = true; changed;) {
      changed = false;
      for (std::int32_t i : waiting) {
        if (!moves[i]) continue;
        const auto [p, k] = pred[i][at[i] + 1];
        if (p < 0 || at[p] > k) continue;  // nobody before, or gone
        const bool leaving = at[p] == k && moves[p] && cells[p][k + 1] != cells[i][at[i]];
        if (!leaving) {
          moves[i] = 0;
          changed = true;
        }
      }
    }
    bool any = false;
    for (std::int32_t i : waiting) {
      if (moves[i]) {
        ++at[i];
        any = true;
      }
    }
    if (!any) return false;
    for (std::size_t i = 0; i < n; ++i) out[i].push_back(cells[i][at[i]]);
  }
  for (auto& p : out) {
    while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
  }
  paths = std::move(out);
  return true;
}

}  // namespace tracs
