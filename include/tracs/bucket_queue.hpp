// A monotone priority queue for A* with integer costs and a consistent heuristic (Dial's
// buckets): the pops come in non-decreasing f, so a bucket per f value makes a push and a pop
// O(1) where a binary heap pays O(log n) (the heap was most of the searches' time). Within one f
// the item pushed last comes out first, which on a grid's many equal-f nodes is the deeper one:
// the search walks one route instead of flooding the f-level.
//
// f values more than kSpan above the first one go to a binary heap beside the buckets (search
// penalties can be huge); they come out once the buckets are empty, which keeps the order
// because every bucket holds a smaller f. Deterministic: the order depends only on the pushes.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace tracs {

class BucketQueue {
 public:
  struct Entry {
    std::int64_t f;
    std::int32_t item;
  };

  // Empties the queue; f values from now on are at least `base`.
  void reset(std::int64_t base) {
    for (std::int64_t k = 0; k <= hi_; ++k) buckets_[static_cast<std::size_t>(k)].clear();
    far_.clear();
    base_ = base;
    cur_ = 0;
    hi_ = -1;
    size_ = 0;
  }

  bool empty() const { return size_ == 0; }

  void push(std::int64_t f, std::int32_t item) {
    ++size_;
    const std::int64_t k = std::max(f - base_, cur_);  // below the last pop only with an inconsistent h
    if (k >= kSpan) {
      far_.emplace_back(f, item);
      std::push_heap(far_.begin(), far_.end(), std::greater<>());
      return;
    }
    if (k > hi_) {
      hi_ = k;
      if (buckets_.size() <= static_cast<std::size_t>(k)) buckets_.resize(static_cast<std::size_t>(k) + 1);
    }
    buckets_[static_cast<std::size_t>(k)].push_back(item);
  }

  // An item of the least f (precondition: !empty()).
  Entry pop() {
    --size_;
    while (cur_ <= hi_ && buckets_[static_cast<std::size_t>(cur_)].empty()) ++cur_;
    if (cur_ <= hi_) {
      std::vector<std::int32_t>& b = buckets_[static_cast<std::size_t>(cur_)];
      const Entry e{base_ + cur_, b.back()};
      b.pop_back();
      return e;
    }
    std::pop_heap(far_.begin(), far_.end(), std::greater<>());
    const Entry e{far_.back().first, far_.back().second};
    far_.pop_back();
    return e;
  }

 private:
  static constexpr std::int64_t kSpan = 1 << 14;
  std::vector<std::vector<std::int32_t>> buckets_;  // index: f - base_; kept between searches
  std::vector<std::pair<std::int64_t, std::int32_t>> far_;
  std::int64_t base_ = 0, cur_ = 0, hi_ = -1;
  std::size_t size_ = 0;
};

}  // namespace tracs
