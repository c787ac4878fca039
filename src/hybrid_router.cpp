#include "tracs/hybrid_router.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "local_access.hpp"
#include "tracs/graph_route_cache.hpp"
#include "tracs/junction_table.hpp"

namespace tracs {

struct HybridRouter::Workspace {
  LocalSearch entry;  // forward from the start
  LocalSearch exit;   // backward from the goal
  GraphSearchScratch graph;
};

namespace {

constexpr int kInf = std::numeric_limits<int>::max();

void append_edge(const RoutingGraph& g, std::int32_t id, std::vector<Cell>& out) {
  const RoutingEdge& e = g.edges()[id];
  out.insert(out.end(), e.cells.begin(), e.cells.end());
  out.push_back(e.to);
}

}  // namespace

HybridRouter::HybridRouter(const RoutingGraph& graph, RouterOptions options)
    : graph_(graph), options_(options), own_(std::make_unique<Workspace>()) {
  if (options_.k < 1) throw std::invalid_argument("HybridRouter: k must be at least 1");
  if (options_.radius < 0) throw std::invalid_argument("HybridRouter: radius must be >= 0");
  if (options_.threads < 1) throw std::invalid_argument("HybridRouter: threads must be >= 1");
  const auto t0 = std::chrono::steady_clock::now();
  if (options_.use_table) {
    table_ = JunctionTable::build(graph_, options_.table_max_bytes, options_.threads);
  }
  if (!table_) cache_ = std::make_unique<GraphRouteCache>(graph_);
  if (table_) {
    const auto& js = graph_.junctions();
    hop_to_.assign(js.size() * 4, -1);
    hop_cells_begin_.assign(js.size() * 4 + 1, 0);
    for (std::size_t j = 0; j < js.size(); ++j) {
      const auto outs = graph_.out_edges(js[j]);
      for (std::size_t slot = 0; slot < 4; ++slot) {
        const std::size_t at = j * 4 + slot;
        if (slot < outs.size()) {
          const RoutingEdge& e = graph_.edges()[outs[slot]];
          hop_to_[at] = graph_.junction_index(e.to);
          hop_cells_.insert(hop_cells_.end(), e.cells.begin(), e.cells.end());
          hop_cells_.push_back(e.to);
        }
        hop_cells_begin_[at + 1] = static_cast<std::int32_t>(hop_cells_.size());
      }
    }
  }
  prepare_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

HybridRouter::~HybridRouter() = default;

// The graph leg between junction indices `from` and `to`, read off the table's next hops.
void HybridRouter::append_table_route(std::int32_t from, std::int32_t to, std::vector<Cell>& out) const {
  std::int32_t at = from;
  // A shortest route visits each junction at most once: the bound only guards corruption.
  for (std::size_t guard = 0; at != to && guard <= table_->junction_count(); ++guard) {
    const std::size_t hop = static_cast<std::size_t>(at) * 4 + table_->next_slot(at, to);
    out.insert(out.end(), hop_cells_.begin() + hop_cells_begin_[hop],
               hop_cells_.begin() + hop_cells_begin_[hop + 1]);
    at = hop_to_[hop];
  }
}

std::vector<Cell> HybridRouter::route_with(Workspace& ws, Cell start, Cell goal, RouterStats& st) const {
  const Grid& grid = graph_.grid();
  if (!grid.is_free(start) || !grid.is_free(goal)) return {};
  if (start == goal) return {start};
  ws.entry.run(graph_, start, true, goal, options_.k, options_.radius, st.expansions);
  ws.exit.run(graph_, goal, false, kNoCell, options_.k, options_.radius, st.expansions);
  const auto& ins = ws.entry.found();
  const auto& outs = ws.exit.found();
  // The direct local route competes first; a composition must be strictly cheaper.
  int best = ws.entry.target_dist() >= 0 ? ws.entry.target_dist() : kInf;
  const Access* best_in = nullptr;
  const Access* best_out = nullptr;
  GraphRoute best_graph;
  if (table_) {
    for (const Access& a : ins) {
      const std::int32_t ja = graph_.junction_index(a.junction);
      for (const Access& b : outs) {
        ++st.table_lookups;
        const int d = table_->distance(ja, graph_.junction_index(b.junction));
        if (d < 0 || a.dist + d + b.dist >= best) continue;
        best = a.dist + d + b.dist;
        best_in = &a;
        best_out = &b;
      }
    }
  } else {
    // Cheapest lower bound first, so most pairs are pruned before any graph search.
    struct Pair {
      int bound;
      std::size_t i, j;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      for (std::size_t j = 0; j < outs.size(); ++j) {
        pairs.push_back(
            {ins[i].dist + grid.manhattan(ins[i].junction, outs[j].junction) + outs[j].dist, i, j});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return std::tie(x.bound, x.i, x.j) < std::tie(y.bound, y.i, y.j);
    });
    for (const Pair& p : pairs) {
      if (p.bound >= best) break;
      bool hit = false;
      GraphRoute r = cache_->get(ins[p.i].junction, outs[p.j].junction, ws.graph, st.expansions, hit);
      ++(hit ? st.cache_hits : st.cache_misses);
      if (r.cost < 0 || ins[p.i].dist + r.cost + outs[p.j].dist >= best) continue;
      best = ins[p.i].dist + r.cost + outs[p.j].dist;
      best_in = &ins[p.i];
      best_out = &outs[p.j];
      best_graph = std::move(r);
    }
  }
  if (best == kInf) return {};
  std::vector<Cell> route;
  route.reserve(static_cast<std::size_t>(best) + 1);
  if (!best_in) {
    ws.entry.append_leg(goal, false, route);
    return route;
  }
  ws.entry.append_leg(best_in->junction, false, route);
  if (table_) {
    append_table_route(graph_.junction_index(best_in->junction), graph_.junction_index(best_out->junction),
                       route);
  } else {
    for (std::int32_t id : best_graph.edges) append_edge(graph_, id, route);
  }
  ws.exit.append_leg(best_out->junction, true, route);
  return route;
}

std::vector<Cell> HybridRouter::route(Cell start, Cell goal) {
  RouterStats st;
  std::vector<Cell> r = route_with(*own_, start, goal, st);
  expansions_ += st.expansions;
  hits_ += st.cache_hits;
  misses_ += st.cache_misses;
  lookups_ += st.table_lookups;
  return r;
}

std::vector<std::vector<Cell>> HybridRouter::route_all(const std::vector<Cell>& starts,
                                                       const std::vector<Cell>& goals,
                                                       const Termination* stop) {
  if (starts.size() != goals.size()) {
    throw std::invalid_argument("HybridRouter::route_all: starts and goals differ in size");
  }
  std::vector<std::vector<Cell>> routes(starts.size());
  constexpr std::size_t kChunk = 64;  // robots per work item: little contention, fair shares
  std::atomic<std::size_t> next{0};
  auto worker = [&](Workspace& ws) {
    RouterStats st;
    for (std::size_t b = next.fetch_add(kChunk); b < starts.size(); b = next.fetch_add(kChunk)) {
      const std::size_t e = std::min(starts.size(), b + kChunk);
      for (std::size_t i = b; i < e; ++i) {
        if (stop != nullptr && stop->time_up()) {
          next = starts.size();  // the other workers stop at their next chunk
          break;
        }
        routes[i] = route_with(ws, starts[i], goals[i], st);
      }
    }
    expansions_ += st.expansions;
    hits_ += st.cache_hits;
    misses_ += st.cache_misses;
    lookups_ += st.table_lookups;
  };
  const std::size_t threads =
      std::min<std::size_t>(static_cast<std::size_t>(options_.threads),
                            std::max<std::size_t>(1, (starts.size() + kChunk - 1) / kChunk));
  std::vector<std::unique_ptr<Workspace>> spaces;
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) {
    spaces.push_back(std::make_unique<Workspace>());
    pool.emplace_back(worker, std::ref(*spaces.back()));
  }
  worker(*own_);
  for (auto& t : pool) t.join();
  return routes;
}

RouterStats HybridRouter::stats() const {
  return {expansions_.load(), hits_.load(), misses_.load(), lookups_.load()};
}

void HybridRouter::reset_stats() {
  expansions_ = 0;
  hits_ = 0;
  misses_ = 0;
  lookups_ = 0;
}

}  // namespace tracs
