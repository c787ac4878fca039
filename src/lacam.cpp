#include "tracs/lacam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "lacam_store.hpp"
#include "tracs/goal_distances.hpp"
#include "tracs/pibt.hpp"

namespace tracs {
namespace {

using Pins = std::vector<std::pair<std::int32_t, std::int32_t>>;
using Span = std::span<const std::int32_t>;

using lacam::Constraint;
using lacam::Node;

std::uint64_t hash_config(Span c) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL ^ c.size();
  for (std::int32_t v : c) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ULL + (h << 6) +
         (h >> 2);
  }
  return h;
}

class Search {
 public:
  Search(lacam::Store& store, const RoutingGraph& graph, const std::vector<Cell>& starts,
         const std::vector<Cell>& goals, const LacamOptions& options, const Termination& stop);
  LacamResult run();

 private:
  bool at_rest(std::size_t i, const std::int32_t* c) const {
    return c[i] == goals_[i] || (c[i] == kGone && opt_.variant == Variant::kVanish);
  }
  bool is_goal(const std::int32_t* c) const;
  Node* make_node(Span c, std::uint64_t key, Node* parent);  // key: hash_config(c)
  void append(Node& h, const Constraint& c);
  void branch(Node& h, std::int32_t c);
  void pins_of(std::int32_t c, Pins& out) const;
  LacamResult extract(const Node* goal) const;
  LacamResult out_of_room() const;  // the node or memory bound was reached
  // Memory held: the store's blocks in use and the distance tables.
  std::size_t bytes_used() const { return store_.bytes() + dist_.bytes(); }

  const Termination* stop_;
  LacamOptions opt_;
  MoveTable moves_;
  std::vector<std::int32_t> goals_;
  Config start_;
  GoalDistances dist_;
  Pibt pibt_;
  Rng rng_;
  lacam::Store& store_;
  LacamStats stats_;
};

Search::Search(lacam::Store& store, const RoutingGraph& graph, const std::vector<Cell>& starts,
               const std::vector<Cell>& goals, const LacamOptions& options, const Termination& stop)
    : stop_(&stop),
      opt_(options),
      moves_(graph),
      goals_(moves_.ids(goals)),
      start_([&] {
        Config c(starts.size());
        for (std::size_t i = 0; i < starts.size(); ++i)
          c[i] = starts[i] == kNoCell ? kGone : moves_.id(starts[i]);
        return c;
      }()),
      dist_(moves_, goals_, options.variant == Variant::kStay ? options.goal_penalty : 0),
      pibt_(moves_, dist_, goals_, options.variant, options.seed, options.swap),
      rng_(options.seed ^ 0x5DEECE66DULL),
      store_(store) {
  store_.reset();
}

bool Search::is_goal(const std::int32_t* c) const {
  const bool partial = !opt_.required.empty();
  std::size_t extra = 0;
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const bool rest = at_rest(i, c);
    if (partial && !opt_.required[i]) {
      extra += rest;
    } else if (!rest) {
      return false;
    }
  }
  return !partial || extra >= opt_.extra;
}

Node* Search::make_node(Span c, std::uint64_t key, Node* parent) {
  Node& h = *store_.nodes.take(1);
  h = Node{};
  const std::size_t n = c.size();
  h.parent = parent;
  h.depth = parent ? parent->depth + 1 : 0;
  h.key = key;
  float* priority = store_.priorities.take(n);
  std::int32_t* config = store_.cells.take(n);
  std::copy(c.begin(), c.end(), config);
  std::int32_t* order = store_.cells.take(n);
  std::int32_t moving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent == nullptr) {  // the start: farther robots first, below any earned priority
      const std::uint32_t d = c[i] == kGone ? 0 : dist_.get(i, c[i]);
      priority[i] = static_cast<float>(d) / static_cast<float>(moves_.size() + 1);
    } else if (c[i] != goals_[i]) {  // priority grows while a robot is away from its goal
      priority[i] = parent->priority[i] + 1;
    } else {
      priority[i] = parent->priority[i] - std::floor(parent->priority[i]);
    }
    const bool leaves = c[i] == kGone || (opt_.variant == Variant::kVanish && c[i] == goals_[i]);
    if (!leaves) order[moving++] = static_cast<std::int32_t>(i);
  }
  std::stable_sort(order, order + moving,
                   [&](std::int32_t a, std::int32_t b) { return priority[a] > priority[b]; });
  h.config = config;
  h.priority = priority;
  h.order = order;
  h.order_size = moving;
  append(h, Constraint{});  // the root constraint: none
  store_.seen.insert(&h);
  ++stats_.nodes;
  return &h;
}

void Search::append(Node& h, const Constraint& c) {
  const auto id = static_cast<std::int32_t>(store_.pool.size());
  store_.pool.push_back(c);
  if (h.last < 0) {
    h.next = id;
  } else {
    store_.pool[static_cast<std::size_t>(h.last)].next = id;
  }
  h.last = id;
}

// Children of a constraint node: pin the next robot in the order to each of its cells.
void Search::branch(Node& h, std::int32_t c) {
  const std::int32_t depth = store_.pool[static_cast<std::size_t>(c)].depth;
  if (depth >= h.order_size) return;
  const std::int32_t i = h.order[depth];
  const std::int32_t v = h.config[i];
  std::array<std::int32_t, 5> cells{};
  std::size_t count = 0;
  for (std::int32_t u : moves_.out(v)) cells[count++] = u;
  cells[count++] = v;
  rng_.shuffle(std::span<std::int32_t>(cells.data(), count));
  for (std::size_t k = 0; k < count; ++k) append(h, Constraint{c, i, cells[k], depth + 1, -1});
}

void Search::pins_of(std::int32_t c, Pins& out) const {
  out.clear();
  for (; c >= 0 && store_.pool[static_cast<std::size_t>(c)].who >= 0;
       c = store_.pool[static_cast<std::size_t>(c)].parent) {
    out.emplace_back(store_.pool[static_cast<std::size_t>(c)].who,
                     store_.pool[static_cast<std::size_t>(c)].where);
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
  Node* const root = open.front();
  bool cut_by_steps = false;
  Config next;
  Pins pins;
  const std::size_t n = goals_.size();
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
    if (h.next < 0 || at_limit) {
      h.next = h.last = -1;
      open.pop_back();
      continue;
    }
    // Memory at every expansion (revisits and failed steps add constraints but no node), the
    // node bound where a node is made.
    if (bytes_used() >= max_bytes) return out_of_room();
    const std::int32_t c = h.next;
    h.next = store_.pool[static_cast<std::size_t>(c)].next;
    if (h.next < 0) h.last = -1;
    branch(h, c);
    pins_of(c, pins);
    ++stats_.expansions;
    if (!pibt_.step(Span(h.config, n), pins, Span(h.order, static_cast<std::size_t>(h.order_size)), next)) {
      continue;
    }
    const std::uint64_t key = hash_config(next);
    if (Node* known = store_.seen.find(next.data(), n, key)) {
      ++stats_.revisits;
      // A shorter way to a known configuration (as LaCAM* rewires): h cannot descend from it,
      // since depths only fall towards the root, so the parent links stay a tree.
      if (h.depth + 1 < known->depth) {
        known->parent = &h;
        known->depth = h.depth + 1;
      }
      open.push_back(opt_.restart > 0 && rng_.uniform() < opt_.restart ? root : known);
      continue;
    }
    if (stats_.nodes >= opt_.max_nodes) return out_of_room();
    open.push_back(make_node(next, key, &h));
  }
  res.status = cut_by_steps ? PlanStatus::kStepLimit : PlanStatus::kNoRoute;
  res.message = cut_by_steps
                    ? fmt::format("step_limit: no plan within {} steps", stop_->max_steps())
                    : std::string("no_route: no configuration sequence brings every robot to its goal");
  res.stats = stats_;
  return res;
}

LacamResult Search::out_of_room() const {
  LacamResult res;
  res.status = PlanStatus::kNoProgress;
  res.message = fmt::format("no_progress: the configuration search kept {} nodes ({} MB) without a plan",
                            stats_.nodes, bytes_used() >> 20);
  res.stats = stats_;
  return res;
}

LacamResult Search::extract(const Node* goal) const {
  LacamResult res;
  res.stats = stats_;
  std::vector<const std::int32_t*> seq;
  for (const Node* n = goal; n != nullptr; n = n->parent) seq.push_back(n->config);
  std::reverse(seq.begin(), seq.end());
  const std::size_t n = goals_.size();
  res.paths.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = res.paths[i];
    for (const std::int32_t* c : seq) {
      const std::int32_t v = c[i];
      if (v == kGone) break;
      p.push_back(moves_.cell(v));
      if (opt_.variant == Variant::kVanish && v == goals_[i]) break;
    }
  }
  return res;
}

}  // namespace

LacamResult lacam_solve_in(lacam::Store& store, const RoutingGraph& graph, const std::vector<Cell>& starts,
                           const std::vector<Cell>& goals, const LacamOptions& options,
                           const Termination& stop) {
  return Search(store, graph, starts, goals, options, stop).run();
}

LacamResult lacam_solve(const RoutingGraph& graph, const std::vector<Cell>& starts,
                        const std::vector<Cell>& goals, const LacamOptions& options,
                        const Termination& stop) {
  lacam::Store store;
  return lacam_solve_in(store, graph, starts, goals, options, stop);
}

}  // namespace tracs
