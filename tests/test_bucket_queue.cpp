#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tracs/bucket_queue.hpp"
#include "tracs/rng.hpp"

namespace tracs {
namespace {

TEST(BucketQueue, PopsLeastFirstAndTheLastPushedOfATie) {
  BucketQueue q;
  q.reset(5);
  q.push(7, 1);
  q.push(5, 2);
  q.push(7, 3);
  q.push(6, 4);
  q.push(5, 5);
  std::vector<std::int32_t> items;
  std::vector<std::int64_t> fs;
  while (!q.empty()) {
    const BucketQueue::Entry e = q.pop();
    items.push_back(e.item);
    fs.push_back(e.f);
  }
  EXPECT_EQ(items, (std::vector<std::int32_t>{5, 2, 4, 3, 1}));
  EXPECT_EQ(fs, (std::vector<std::int64_t>{5, 5, 6, 7, 7}));
}

TEST(BucketQueue, FarValuesComeAfterTheBucketsInOrder) {
  BucketQueue q;
  q.reset(0);
  q.push(1'000'000'000, 1);  // a "never cross" penalty
  q.push(3, 2);
  q.push(500'000, 3);
  q.push(1'000'000'000, 0);
  ASSERT_EQ(q.pop().item, 2);
  q.push(4, 4);  // pushes after a pop keep f >= the last popped, as in A*
  EXPECT_EQ(q.pop().item, 4);
  EXPECT_EQ(q.pop().f, 500'000);
  EXPECT_EQ(q.pop().item, 0);  // far ties: lower item first
  EXPECT_EQ(q.pop().item, 1);
  EXPECT_TRUE(q.empty());
}

TEST(BucketQueue, MonotonePushesPopInOrderAndResetForgetsAll) {
  Rng rng(7);
  BucketQueue q;
  for (int round = 0; round < 3; ++round) {
    q.reset(100);
    q.push(150, -1);  // left behind: reset must drop it
    q.reset(100);
    std::int64_t last = 100;
    std::vector<std::int64_t> popped;
    std::size_t pushed = 0;
    q.push(100, 0);
    ++pushed;
    while (!q.empty()) {
      const BucketQueue::Entry e = q.pop();
      EXPECT_GE(e.f, last);
      EXPECT_GE(e.item, 0);
      last = e.f;
      popped.push_back(e.f);
      for (int k = 0; k < 2 && pushed < 2000; ++k, ++pushed) {
        q.push(e.f + static_cast<std::int64_t>(rng.below(40000)), static_cast<std::int32_t>(pushed));
      }
    }
    EXPECT_EQ(popped.size(), pushed);
    EXPECT_TRUE(std::is_sorted(popped.begin(), popped.end()));
  }
}

}  // namespace
}  // namespace tracs
