#include "tracs/junction_table.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <thread>

namespace tracs {

namespace {

// The junction graph with edges reversed, as CSR, plus each edge's slot in its source's
// out_edges() list (what the table stores as the next hop).
struct ReverseGraph {
  std::vector<std::int32_t> begin;  // per junction index
  std::vector<std::int32_t> from;   // source junction index of the in-edge
  std::vector<std::int32_t> length;
  std::vector<std::uint8_t> slot;
  int max_length = 1;
};

ReverseGraph reverse_of(const RoutingGraph& g) {
  const auto& js = g.junctions();
  const auto& es = g.edges();
  ReverseGraph r;
  r.begin.assign(js.size() + 1, 0);
  for (const auto& e : es) ++r.begin[g.junction_index(e.to) + 1];
  for (std::size_t i = 0; i < js.size(); ++i) r.begin[i + 1] += r.begin[i];
  r.from.resize(es.size());
  r.length.resize(es.size());
  r.slot.resize(es.size());
  std::vector<std::int32_t> fill(r.begin.begin(), r.begin.end() - 1);
  for (std::size_t j = 0; j < js.size(); ++j) {
    const auto outs = g.out_edges(js[j]);
    for (std::size_t s = 0; s < outs.size(); ++s) {
      const RoutingEdge& e = es[outs[s]];
      const std::int32_t at = fill[g.junction_index(e.to)]++;
      r.from[at] = static_cast<std::int32_t>(j);
      r.length[at] = e.length();
      r.slot[at] = static_cast<std::uint8_t>(s);
      r.max_length = std::max(r.max_length, e.length());
    }
  }
  return r;
}

// Dijkstra towards `target` over reversed edges with a bucket queue (integer lengths).
// Returns false when some distance does not fit 16 bits.
bool fill_row(const ReverseGraph& r, std::int32_t target, const std::vector<std::size_t>& pos,
              std::vector<std::int32_t>& dist, std::vector<std::vector<std::int32_t>>& buckets,
              std::uint16_t* drow, std::uint8_t* hrow) {
  constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max();
  std::fill(dist.begin(), dist.end(), kInf);
  const std::size_t nb = buckets.size();
  dist[target] = 0;
  hrow[pos[target]] = 0;
  buckets[0].push_back(target);
  std::size_t pending = 1;
  for (std::int64_t cur = 0; pending > 0; ++cur) {
    auto& bucket = buckets[static_cast<std::size_t>(cur) % nb];
    for (std::size_t i = 0; i < bucket.size(); ++i) {
      const std::int32_t x = bucket[i];
      if (dist[x] != cur) continue;  // stale entry
      for (std::int32_t at = r.begin[x]; at < r.begin[x + 1]; ++at) {
        const std::int32_t a = r.from[at];
        const std::int32_t nd = static_cast<std::int32_t>(cur) + r.length[at];
        if (nd < dist[a]) {
          dist[a] = nd;
          hrow[pos[a]] = r.slot[at];
          buckets[static_cast<std::size_t>(nd) % nb].push_back(a);
          ++pending;
        }
      }
    }
    pending -= bucket.size();
    bucket.clear();
  }
  for (std::size_t a = 0; a < dist.size(); ++a) {
    if (dist[a] == kInf) {
      drow[pos[a]] = JunctionTable::kNoPath;
    } else if (dist[a] >= JunctionTable::kNoPath) {
      return false;
    } else {
      drow[pos[a]] = static_cast<std::uint16_t>(dist[a]);
    }
  }
  return true;
}

std::uint64_t morton(Point p) {
  std::uint64_t key = 0;
  for (int bit = 0; bit < 31; ++bit) {
    key |= static_cast<std::uint64_t>((p.x >> bit) & 1) << (2 * bit);
    key |= static_cast<std::uint64_t>((p.y >> bit) & 1) << (2 * bit + 1);
  }
  return key;
}

}  // namespace

std::unique_ptr<JunctionTable> JunctionTable::build(const RoutingGraph& graph, std::size_t max_bytes,
                                                    int threads) {
  const std::size_t n = graph.junctions().size();
  if (n == 0 || n > max_bytes / 3 / n) return nullptr;
  const ReverseGraph r = reverse_of(graph);
  auto table = std::unique_ptr<JunctionTable>(new JunctionTable());
  table->count_ = n;
  std::vector<std::int32_t> order(n);
  for (std::size_t j = 0; j < n; ++j) order[j] = static_cast<std::int32_t>(j);
  std::vector<std::uint64_t> key(n);
  for (std::size_t j = 0; j < n; ++j) key[j] = morton(graph.grid().point(graph.junctions()[j]));
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return key[a] < key[b];  // keys are distinct: one junction per cell
  });
  table->pos_.resize(n);
  for (std::size_t i = 0; i < n; ++i) table->pos_[order[i]] = i;
  table->dist_.assign(n * n, kNoPath);
  table->hop_.assign(n * n, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> ok{true};
  auto worker = [&]() {
    std::vector<std::int32_t> dist(n);
    std::vector<std::vector<std::int32_t>> buckets(static_cast<std::size_t>(r.max_length) + 1);
    for (std::size_t t = next++; t < n && ok; t = next++) {
      const std::size_t at = table->pos_[t] * n;
      if (!fill_row(r, static_cast<std::int32_t>(t), table->pos_, dist, buckets, &table->dist_[at],
                    &table->hop_[at])) {
        ok = false;
      }
    }
  };
  const int count = std::clamp(threads, 1, 64);
  std::vector<std::thread> pool;
  for (int i = 1; i < count; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!ok) return nullptr;
  return table;
}

}  // namespace tracs
