#include "tracs/lacam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "tracs/goal_distances.hpp"
#include "tracs/pibt.hpp"

namespace tracs {
namespace {

using Pins = std::vector<std::pair<std::int32_t, std::int32_t>>;

// A constraint node: "robot `who` goes to `where`", on top of its parent's constraints. Kept in
// one pool as a linked list, so a child costs 16 bytes instead of a copy of all its pins.
struct Constraint {
  std::int32_t parent = -1;
  std::int32_t who = -1;
  std::int32_t where = -1;
  std::int32_t depth = 0;
};

// A high-level node: a configuration, how it was reached, and the constraints still to try.
struct Node {
  Config config;
  Node* parent = nullptr;
  std::int64_t depth = 0;
  std::vector<float> priority;
  std::vector<std::int32_t> order;  // robots that still move, highest priority first
  // Constraint nodes (pool ids), breadth first: tree[next_constraint] is tried next. A vector
  // and an index rather than a std::deque, whose first block alone is 512 bytes: on small fleets
  // that was most of a node.
  std::vector<std::int32_t> tree;
  std::size_t next_constraint = 0;
};

std::uint64_t hash_config(const Config& c) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL ^ c.size();
  for (std::int32_t v : c) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ULL + (h << 6) +
         (h >> 2);
  }
  return h;
}

class Search {
 public:
  Search(const RoutingGraph& graph, const std::vector<Cell>& starts, const std::vector<Cell>& goals,
         const LacamOptions& options, const Termination& stop);
  LacamResult run();

 private:
  bool at_rest(std::size_t i, const Config& c) const {
    return c[i] == goals_[i] || (c[i] == kGone && opt_.variant == Variant::kVanish);
  }
  bool is_goal(const Config& c) const;
  Node* make_node(Config c, std::uint64_t key, Node* parent);  // key: hash_config(c)
  Node* find(const Config& c, std::uint64_t h) const;
  void branch(Node& h, std::int32_t c);
  void pins_of(std::int32_t c, Pins& out) const;
  LacamResult extract(const Node* goal) const;
  // Memory held: per node its configuration, priorities and order (12 B a robot) and about
  // kNodeBytes of bookkeeping (the node, its heap blocks, its entry in seen_); per constraint
  // 20 B (the pool entry and its id in a tree).
  static constexpr std::size_t kNodeBytes = 320;
  std::size_t bytes_used() const {
    return stats_.nodes * (goals_.size() * 12 + kNodeBytes) + pool_.size() * (sizeof(Constraint) + 4) +
           dist_.bytes();
  }

  const Termination* stop_;
  LacamOptions opt_;
  MoveTable moves_;
  std::vector<std::int32_t> goals_;
  Config start_;
  GoalDistances dist_;
  Pibt pibt_;
  Rng rng_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<Constraint> pool_{Constraint{}};  // [0]: the empty constraint
  std::unordered_map<std::uint64_t, std::vector<Node*>> seen_;
  LacamStats stats_;
};

Search::Search(const RoutingGraph& graph, const std::vector<Cell>& starts, const std::vector<Cell>& goals,
               const LacamOptions& options, const Termination& stop)
    : stop_(&stop),
      opt_(options),
      moves_(graph),
      goals_([&] {
        std::vector<std::int32_t> g(goals.size());
        for (std::size_t i = 0; i < goals.size(); ++i) g[i] = moves_.id(goals[i]);
        return g;
      }()),
      start_([&] {
        Config c(starts.size());
        for (std::size_t i = 0; i < starts.size(); ++i)
          c[i] = starts[i] == kNoCell ? kGone : moves_.id(starts[i]);
        return c;
      }()),
      dist_(moves_, goals_, options.variant == Variant::kStay ? options.goal_penalty : 0),
      pibt_(moves_, dist_, goals_, options.variant, options.seed),
      rng_(options.seed ^ 0x5DEECE66DULL) {}

bool Search::is_goal(const Config& c) const {
  const bool partial = !opt_.required.empty();
  std::size_t extra = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool rest = at_rest(i, c);
    if (partial && !opt_.required[i]) {
      extra += rest;
    } else if (!rest) {
      return false;
    }
  }
  return !partial || extra >= opt_.extra;
}

Node* Search::make_node(Config c, std::uint64_t key, Node* parent) {
  auto node = std::make_unique<Node>();
  Node& h = *node;
  const std::size_t n = c.size();
  h.parent = parent;
  h.depth = parent ? parent->depth + 1 : 0;
  h.priority.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (parent == nullptr) {  // the start: farther robots first, below any earned priority
      const std::uint32_t d = c[i] == kGone ? 0 : dist_.get(i, c[i]);
      h.priority[i] = static_cast<float>(d) / static_cast<float>(moves_.size() + 1);
    } else if (c[i] != goals_[i]) {  // priority grows while a robot is away from its goal
      h.priority[i] = parent->priority[i] + 1;
    } else {
      h.priority[i] = parent->priority[i] - std::floor(parent->priority[i]);
    }
    const bool leaves = c[i] == kGone || (opt_.variant == Variant::kVanish && c[i] == goals_[i]);
    if (!leaves) h.order.push_back(static_cast<std::int32_t>(i));
  }
  std::stable_sort(h.order.begin(), h.order.end(),
                   [&](std::int32_t a, std::int32_t b) { return h.priority[a] > h.priority[b]; });
  h.config = std::move(c);
  h.tree.push_back(0);  // the root constraint: none
  seen_[key].push_back(&h);
  nodes_.push_back(std::move(node));
  ++stats_.nodes;
  return &h;
}

Node* Search::find(const Config& c, std::uint64_t h) const {
  const auto it = seen_.find(h);
  if (it == seen_.end()) return nullptr;
  for (Node* n : it->second) {
    if (n->config == c) return n;
  }
  return nullptr;
}

// Children of a constraint node: pin the next robot in the order to each of its cells.
void Search::branch(Node& h, std::int32_t c) {
  const std::int32_t depth = pool_[static_cast<std::size_t>(c)].depth;
  if (static_cast<std::size_t>(depth) >= h.order.size()) return;
  const std::int32_t i = h.order[static_cast<std::size_t>(depth)];
  const std::int32_t v = h.config[i];
  std::vector<std::int32_t> cells(moves_.out(v).begin(), moves_.out(v).end());
  cells.push_back(v);
  rng_.shuffle(cells);
  for (std::int32_t u : cells) {
    h.tree.push_back(static_cast<std::int32_t>(pool_.size()));
    pool_.push_back({c, i, u, depth + 1});
  }
}

void Search::pins_of(std::int32_t c, Pins& out) const {
  out.clear();
  for (; c > 0; c = pool_[static_cast<std::size_t>(c)].parent) {
    out.emplace_back(pool_[static_cast<std::size_t>(c)].who, pool_[static_cast<std::size_t>(c)].where);
  }
  std::reverse(out.begin(), out.end());
}

LacamResult Search::run() {
  LacamResult res;
  const std::size_t max_bytes = opt_.max_memory_mb * (std::size_t{1} << 20);
  // Every robot off its goal needs a distance table from the first step on (PIBT's demand
  // marks): refuse at once when those alone would pass the memory bound.
  std::size_t away = 0;
  for (std::size_t i = 0; i < start_.size(); ++i) away += start_[i] != kGone && start_[i] != goals_[i];
  if (away * dist_.table_bytes() > max_bytes / 2) {
    res.status = PlanStatus::kNoProgress;
    res.message = fmt::format(
        "no_progress: the configuration search needs about {} MB of distance "
        "tables for {} robots off their goals, more than half its {} MB",
        (away * dist_.table_bytes()) >> 20, away, opt_.max_memory_mb);
    return res;
  }
  std::vector<Node*> open{make_node(start_, hash_config(start_), nullptr)};
  bool cut_by_steps = false;
  Config next;
  Pins pins;
  while (!open.empty()) {
    if (stop_->time_up()) {
      res.status = PlanStatus::kTimeLimit;
      res.message =
          fmt::format("time_limit: passed in the configuration search after {} nodes", stats_.nodes);
      res.stats = stats_;
      return res;
    }
    Node& h = *open.back();
    if (is_goal(h.config)) return extract(&h);
    // A node at the step limit has no successors worth trying.
    const bool at_limit = stop_->max_steps() > 0 && h.depth + 1 > stop_->max_steps();
    cut_by_steps |= at_limit;
    if (h.next_constraint == h.tree.size() || at_limit) {
      std::vector<std::int32_t>().swap(h.tree);  // its memory back
      h.next_constraint = 0;
      open.pop_back();
      continue;
    }
    const std::int32_t c = h.tree[h.next_constraint++];
    branch(h, c);
    pins_of(c, pins);
    ++stats_.expansions;
    if (!pibt_.step(h.config, pins, h.order, next)) continue;
    const std::uint64_t key = hash_config(next);
    if (Node* known = find(next, key)) {
      ++stats_.revisits;
      // A shorter way to a known configuration (as LaCAM* rewires): h cannot descend from it,
      // since depths only fall towards the root, so the parent links stay a tree.
      if (h.depth + 1 < known->depth) {
        known->parent = &h;
        known->depth = h.depth + 1;
      }
      open.push_back(known);
      continue;
    }
    if (stats_.nodes >= opt_.max_nodes || bytes_used() >= max_bytes) {
      res.status = PlanStatus::kNoProgress;
      res.message = fmt::format("no_progress: the configuration search kept {} nodes ({} MB) without a plan",
                                stats_.nodes, bytes_used() >> 20);
      res.stats = stats_;
      return res;
    }
    open.push_back(make_node(next, key, &h));
  }
  res.status = cut_by_steps ? PlanStatus::kStepLimit : PlanStatus::kNoRoute;
  res.message = cut_by_steps
                    ? fmt::format("step_limit: no plan within {} steps", stop_->max_steps())
                    : std::string("no_route: no configuration sequence brings every robot to its goal");
  res.stats = stats_;
  return res;
}

LacamResult Search::extract(const Node* goal) const {
  LacamResult res;
  res.stats = stats_;
  std::vector<const Config*> seq;
  for (const Node* n = goal; n != nullptr; n = n->parent) seq.push_back(&n->config);
  std::reverse(seq.begin(), seq.end());
  const std::size_t n = goals_.size();
  res.paths.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = res.paths[i];
    for (const Config* c : seq) {
      const std::int32_t v = (*c)[i];
      if (v == kGone) break;
      p.push_back(moves_.cell(v));
      if (opt_.variant == Variant::kVanish && v == goals_[i]) break;
    }
  }
  return res;
}

}  // namespace

LacamResult lacam_solve(const RoutingGraph& graph, const std::vector<Cell>& starts,
                        const std::vector<Cell>& goals, const LacamOptions& options,
                        const Termination& stop) {
  return Search(graph, starts, goals, options, stop).run();
}

}  // namespace tracs
