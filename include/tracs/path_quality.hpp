// Path quality (SPEC §2, paper sec. III "Path Quality"): a route's moves over the shortest
// 4-connected grid distance (BFS on the undirected grid), grouped by that distance into the
// buckets 0-20, 20-50, 50-100 and 100+. Shared by `tracs bench path-quality` and the harness.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tracs/grid.hpp"
#include "tracs/hybrid_router.hpp"

namespace tracs {

struct DistanceBucket {
  const char* name;
  int lo;  // smallest BFS distance in the bucket
  int hi;  // first distance past it; -1: no upper end
};
// Distance 0 (start = goal) has no ratio and is never sampled.
inline constexpr std::array<DistanceBucket, 4> kPathQualityBuckets = {
    {{"0-20", 1, 20}, {"20-50", 20, 50}, {"50-100", 50, 100}, {"100+", 100, -1}}};
// Bucket index of a BFS distance, -1 for 0 or unreachable.
int bucket_of(int bfs_distance);

struct PathQualityOptions {
  int pairs_per_bucket = 100;
  std::uint64_t seed = 1;
};

struct PathQualityPair {
  Cell start = kNoCell;
  Cell goal = kNoCell;
  int bucket = -1;
  int bfs_distance = 0;
  int route_length = -1;  // moves of the route; -1 when the router found none
  double ratio = 0.0;     // route_length / bfs_distance (0 when unroutable)
};

struct BucketSummary {
  std::string bucket;
  std::size_t count = 0;       // routed pairs (the statistics are over these)
  std::size_t unroutable = 0;  // sampled pairs the router could not route
  double mean = 0.0, median = 0.0, p5 = 0.0, p95 = 0.0;
};

struct PathQualityReport {
  std::vector<PathQualityPair> pairs;
  std::vector<BucketSummary> buckets;  // one per kPathQualityBuckets entry, in that order
};

// Up to pairs_per_bucket pairs per bucket: each start is a uniform free cell, and it gives
// every bucket that still needs pairs one goal drawn uniformly among the cells at that
// bucket's BFS distance. Buckets a map cannot fill (a small map has no 100+ pairs) stay short.
std::vector<PathQualityPair> sample_path_quality_pairs(const Grid& grid, const PathQualityOptions& options);

// Routes every pair with route_all and fills route_length, ratio and the per-bucket summary.
PathQualityReport measure_path_quality(HybridRouter& router, std::vector<PathQualityPair> pairs);

// Linear interpolation between order statistics (numpy's default); `sorted` must be sorted.
double percentile(const std::vector<double>& sorted, double p);

}  // namespace tracs
