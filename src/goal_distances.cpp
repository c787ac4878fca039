#include "tracs/goal_distances.hpp"

#include <algorithm>
#include <functional>
#include <type_traits>

namespace tracs {

std::vector<std::int32_t> MoveTable::ids(std::span<const Cell> cells) const {
  std::vector<std::int32_t> d;
  d.reserve(cells.size());
  for (Cell c : cells) d.push_back(id(c));
  return d;
}

MoveTable::MoveTable(const RoutingGraph& graph) {
  const Grid& grid = graph.grid();
  id_.assign(grid.size(), -1);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (!grid.is_free(c)) continue;
    id_[c] = static_cast<std::int32_t>(cell_.size());
    cell_.push_back(c);
  }
  const std::size_t n = cell_.size();
  out_.assign(4 * n, -1);
  in_.assign(4 * n, -1);
  out_count_.assign(n, 0);
  in_count_.assign(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    for (Move m : kMoves) {
      if (!(graph.moves(cell_[v]) & m)) continue;
      const Cell to = grid.step(cell_[v], m);
      if (to == kNoCell || !graph.allows(cell_[v], to)) continue;
      const std::int32_t u = id_[to];
      out_[4 * v + out_count_[v]++] = u;
      in_[4 * static_cast<std::size_t>(u) + in_count_[u]++] = static_cast<std::int32_t>(v);
    }
  }
}

GoalDistances::GoalDistances(const MoveTable& moves, std::vector<std::int32_t> goals, int goal_penalty)
    : moves_(&moves),
      goals_(std::move(goals)),
      goal_penalty_(std::max(0, goal_penalty)),
      tables_(goals_.size()) {
  if (goal_penalty_ == 0) return;
  is_goal_.assign(static_cast<std::size_t>(moves.size()), 0);
  for (std::int32_t g : goals_) is_goal_[g] = 1;
}

// Dijkstra over the moves into each cell (costs 1, or 1 + goal_penalty into another robot's
// goal), run only until v is settled and resumed on the next query.
std::uint32_t GoalDistances::get_weighted(std::size_t i, std::int32_t v) {
  Table& t = tables_[i];
  const auto greater = std::greater<std::uint64_t>();
  if (t.dist.empty()) {
    ++started_;
    t.dist.assign(static_cast<std::size_t>(moves_->size()), kUnreachable);
    t.settled.assign(static_cast<std::size_t>(moves_->size()), 0);
    t.dist[goals_[i]] = 0;
    t.heap.push_back(static_cast<std::uint64_t>(goals_[i]));
  }
  while ((v < 0 || !t.settled[v]) && !t.heap.empty()) {  // v < 0: to the end
    std::pop_heap(t.heap.begin(), t.heap.end(), greater);
    const std::uint64_t top = t.heap.back();
    t.heap.pop_back();
    const auto u = static_cast<std::int32_t>(top & 0xFFFFFFFFu);
    const auto d = static_cast<std::uint32_t>(top >> 32);
    if (t.settled[u] || d != t.dist[u]) continue;
    t.settled[u] = 1;
    // The move p -> u costs 1, more when u is another robot's goal.
    const std::uint32_t w =
        1 + (is_goal_[u] && u != goals_[i] ? static_cast<std::uint32_t>(goal_penalty_) : 0);
    for (std::int32_t p : moves_->in(u)) {
      if (t.settled[p] || t.dist[p] <= d + w || walled(p)) continue;
      t.dist[p] = d + w;
      t.heap.push_back((static_cast<std::uint64_t>(d + w) << 32) | static_cast<std::uint32_t>(p));
      std::push_heap(t.heap.begin(), t.heap.end(), greater);
    }
  }
  return v >= 0 && t.settled[v] ? t.dist[v] : kUnreachable;
}

void GoalDistances::reset(std::size_t i) {
  if (scratch_owner_ == i) scratch_owner_ = static_cast<std::size_t>(-1);
  Table& t = tables_[i];
  if (t.dist.empty()) return;
  --started_;
  t.dist.clear();  // keeps the capacity: a restart reuses it
  t.frontier.clear();
  t.heap.clear();
  t.settled.clear();
}

void GoalDistances::start(std::size_t i, Table& t) const {
  const auto cells = static_cast<std::size_t>(moves_->size());
  if (&t == &scratch_ && t.dist.size() == cells && 2 * scratch_labelled_.size() < cells) {
    // The scratch table is filled again for robot after robot, mostly in part: clearing the
    // cells it labelled costs less than clearing all of them.
    for (const std::int32_t v : scratch_labelled_) t.dist[static_cast<std::size_t>(v)] = kUnreachable;
  } else {
    t.dist.assign(cells, kUnreachable);
  }
  t.dist[goals_[i]] = 0;
  t.frontier.assign(1, goals_[i]);
  if (&t == &scratch_) scratch_labelled_.assign(1, goals_[i]);
}

// A table read lazily goes on from its frontier: through the shared queue, which stays warm,
// for at least kChunk cells, so that a search stepping just past the labelled cells does not
// copy the frontier in and out for every cell.
void GoalDistances::run_bfs(Table& t, std::int32_t until) const {
  if (t.frontier.empty() || (until >= 0 && t.dist[until] != kUnreachable)) return;
  constexpr std::size_t kChunk = 256;
  // Every cell enters the queue once: room for all of them, written through a plain index.
  queue_.resize(static_cast<std::size_t>(moves_->size()));
  std::int32_t* q = queue_.data();
  std::copy(t.frontier.begin(), t.frontier.end(), q);
  std::uint32_t* dist = t.dist.data();
  std::size_t head = 0, tail = t.frontier.size();
  const std::uint8_t* wall = blocked_ != nullptr ? blocked_->data() : nullptr;
  // Expands cells while `more()`, testing for walls only where there are any.
  const auto expand = [&](auto walls, auto more) {
    while (head < tail && more()) {
      const std::int32_t u = q[head++];
      const std::uint32_t d = dist[u] + 1;
      for (std::int32_t p : moves_->in(u)) {
        if (dist[p] != kUnreachable) continue;
        if constexpr (decltype(walls)::value) {
          if (wall[p] != 0) continue;
        }
        dist[p] = d;
        q[tail++] = p;
      }
    }
  };
  const auto expand_while = [&](auto more) {
    if (wall == nullptr) {
      expand(std::false_type{}, more);
    } else {
      expand(std::true_type{}, more);
    }
  };
  if (until < 0) {
    expand_while([] { return true; });
  } else {
    expand_while([&] { return dist[until] == kUnreachable; });
    expand_while([&] { return head < kChunk; });
  }
  if (&t == &scratch_) scratch_labelled_.insert(scratch_labelled_.end(), q + t.frontier.size(), q + tail);
  t.frontier.assign(q + head, q + tail);
}

std::uint32_t GoalDistances::get(std::size_t i, std::int32_t v) {
  if (v == goals_[i]) return 0;  // without a table: most robots only ever ask this
  Table& t = tables_[i];
  if (goal_penalty_ > 0) return get_weighted(i, v);
  if (t.dist.empty()) {
    ++started_;
    start(i, t);
  }
  return label(t, v);
}

GoalDistances::Table& GoalDistances::open_table(std::size_t i) {
  Table& t = tables_[i];
  if (!t.dist.empty()) return t;
  if (scratch_owner_ == i) return scratch_;
  const bool keep = max_bytes_ == 0 || bytes() + table_bytes() <= max_bytes_;
  Table& into = keep ? t : scratch_;
  if (keep) {
    ++started_;
  } else {
    scratch_owner_ = i;
  }
  start(i, into);
  return into;
}

std::span<const std::uint32_t> GoalDistances::table(std::size_t i) {
  if (goal_penalty_ > 0) {  // kept whatever the bound (no user needs it bounded)
    get_weighted(i, -1);
    return tables_[i].dist;
  }
  Table& t = open_table(i);
  run_bfs(t, -1);
  return t.dist;
}

GoalDistances::Lazy GoalDistances::lazy(std::size_t i) {
  if (goal_penalty_ > 0) return Lazy(table(i));
  Table& t = open_table(i);
  return {t.dist.data(), this, &t};
}

}  // namespace tracs
