#include "tracs/path_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tracs/grid_search.hpp"
#include "tracs/rng.hpp"

namespace tracs {

int bucket_of(int d) {
  for (std::size_t b = 0; b < kPathQualityBuckets.size(); ++b) {
    const DistanceBucket& k = kPathQualityBuckets[b];
    if (d >= k.lo && (k.hi < 0 || d < k.hi)) return static_cast<int>(b);
  }
  return -1;
}

std::vector<PathQualityPair> sample_path_quality_pairs(const Grid& grid, const PathQualityOptions& options) {
  std::vector<Cell> free;
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    if (grid.is_free(c)) free.push_back(c);
  }
  std::vector<PathQualityPair> pairs;
  if (free.empty() || options.pairs_per_bucket <= 0) return pairs;
  constexpr std::size_t kBuckets = kPathQualityBuckets.size();
  std::array<int, kBuckets> have{};
  std::array<std::vector<Cell>, kBuckets> at;
  Rng rng(options.seed);
  // Each start adds at most one pair per bucket; a bucket no start can fill would otherwise
  // keep us sampling forever, so the number of starts is bounded.
  const std::size_t max_starts = 20 * static_cast<std::size_t>(options.pairs_per_bucket) + 200;
  for (std::size_t tries = 0; tries < max_starts; ++tries) {
    if (std::all_of(have.begin(), have.end(), [&](int h) { return h >= options.pairs_per_bucket; })) {
      break;
    }
    const Cell s = free[rng.below(free.size())];
    const std::vector<std::int32_t> dist = bfs_distances(grid, s);
    for (auto& v : at) v.clear();
    for (Cell c : free) {
      const int b = bucket_of(dist[c]);
      if (b >= 0) at[b].push_back(c);
    }
    for (std::size_t b = 0; b < kBuckets; ++b) {
      if (have[b] >= options.pairs_per_bucket || at[b].empty()) continue;
      const Cell g = at[b][rng.below(at[b].size())];
      pairs.push_back({s, g, static_cast<int>(b), dist[g], -1, 0.0});
      ++have[b];
    }
  }
  return pairs;
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

PathQualityReport measure_path_quality(HybridRouter& router, std::vector<PathQualityPair> pairs) {
  std::vector<Cell> starts, goals;
  for (const auto& p : pairs) {
    starts.push_back(p.start);
    goals.push_back(p.goal);
  }
  const auto routes = router.route_all(starts, goals);
  PathQualityReport report;
  std::array<std::vector<double>, kPathQualityBuckets.size()> ratios;
  report.buckets.resize(kPathQualityBuckets.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    PathQualityPair& p = pairs[i];
    BucketSummary& s = report.buckets[p.bucket];
    if (routes[i].empty()) {
      ++s.unroutable;
      continue;
    }
    p.route_length = static_cast<int>(routes[i].size()) - 1;
    p.ratio = static_cast<double>(p.route_length) / p.bfs_distance;
    ratios[p.bucket].push_back(p.ratio);
  }
  for (std::size_t b = 0; b < kPathQualityBuckets.size(); ++b) {
    BucketSummary& s = report.buckets[b];
    std::vector<double>& r = ratios[b];
    std::sort(r.begin(), r.end());
    s.bucket = kPathQualityBuckets[b].name;
    s.count = r.size();
    if (r.empty()) continue;
    s.mean = std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
    s.median = percentile(r, 0.5);
    s.p5 = percentile(r, 0.05);
    s.p95 = percentile(r, 0.95);
  }
  report.pairs = std::move(pairs);
  return report;
}

}  // namespace tracs
