// Path-quality measurement (SPEC §2): bucket bounds, reproducible sampling, percentiles and
// the per-bucket summary of routed pairs.
#include <gtest/gtest.h>

#include <sstream>

#include "toy_orientation.hpp"
#include "tracs/grid_search.hpp"
#include "tracs/map_io.hpp"
#include "tracs/path_quality.hpp"

namespace tracs {
namespace {

TEST(PathQuality, BucketBounds) {
  EXPECT_EQ(bucket_of(0), -1);
  EXPECT_EQ(bucket_of(-1), -1);
  EXPECT_EQ(bucket_of(1), 0);
  EXPECT_EQ(bucket_of(19), 0);
  EXPECT_EQ(bucket_of(20), 1);
  EXPECT_EQ(bucket_of(49), 1);
  EXPECT_EQ(bucket_of(50), 2);
  EXPECT_EQ(bucket_of(99), 2);
  EXPECT_EQ(bucket_of(100), 3);
  EXPECT_EQ(bucket_of(5000), 3);
}

TEST(PathQuality, PercentileInterpolates) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_DOUBLE_EQ(percentile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(percentile({7.0}, 0.95), 7.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0}, 0.5), 1.5);
}

TEST(PathQuality, SamplingIsReproducibleAndBucketed) {
  const Grid g = read_map(TRACS_TEST_DATA "/warehouse-10-20-10-2-1.map");
  const PathQualityOptions opt{.pairs_per_bucket = 30, .seed = 5};
  const auto a = sample_path_quality_pairs(g, opt);
  const auto b = sample_path_quality_pairs(g, opt);
  ASSERT_EQ(a.size(), 120u);  // this map has pairs in every bucket
  std::array<int, 4> per{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].goal, b[i].goal);
    EXPECT_EQ(bfs_distances(g, a[i].start)[a[i].goal], a[i].bfs_distance);
    EXPECT_EQ(bucket_of(a[i].bfs_distance), a[i].bucket);
    ++per[a[i].bucket];
  }
  EXPECT_EQ(per, (std::array<int, 4>{30, 30, 30, 30}));
  const auto c = sample_path_quality_pairs(g, {.pairs_per_bucket = 30, .seed = 6});
  bool same = a.size() == c.size();
  for (std::size_t i = 0; same && i < a.size(); ++i) {
    same = a[i].start == c[i].start && a[i].goal == c[i].goal;
  }
  EXPECT_FALSE(same);  // another seed, other pairs
}

TEST(PathQuality, SmallMapLeavesLongBucketsEmpty) {
  std::istringstream in("type octile\nheight 3\nwidth 8\nmap\n........\n.@@.@@..\n........\n");
  const Grid g = parse_map(in, "small.map");
  const auto pairs = sample_path_quality_pairs(g, {.pairs_per_bucket = 10, .seed = 1});
  ASSERT_EQ(pairs.size(), 10u);
  for (const auto& p : pairs) EXPECT_EQ(p.bucket, 0);
}

TEST(PathQuality, SummaryOverRoutedPairs) {
  const Grid g = read_map(TRACS_TEST_DATA "/warehouse-10-20-10-2-1.map");
  const RoutingGraph rg = test::toy_oriented_graph(g);
  HybridRouter router(rg, {.use_table = false});
  const auto report = measure_path_quality(router, sample_path_quality_pairs(g, {.pairs_per_bucket = 20}));
  ASSERT_EQ(report.buckets.size(), 4u);
  for (std::size_t b = 0; b < 4; ++b) {
    const BucketSummary& s = report.buckets[b];
    EXPECT_EQ(s.bucket, kPathQualityBuckets[b].name);
    EXPECT_EQ(s.count + s.unroutable, 20u);
    if (s.count == 0) continue;
    EXPECT_GE(s.p5, 1.0);  // nothing beats the undirected shortest path
    EXPECT_LE(s.p5, s.median);
    EXPECT_LE(s.median, s.p95);
  }
  for (const auto& p : report.pairs) {
    if (p.route_length < 0) continue;
    EXPECT_GE(p.route_length, p.bfs_distance);
    EXPECT_DOUBLE_EQ(p.ratio, static_cast<double>(p.route_length) / p.bfs_distance);
  }
}

}  // namespace
}  // namespace tracs
