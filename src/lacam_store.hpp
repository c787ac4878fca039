// Storage for LaCAM's search (lacam.cpp): blocks that never move, and a hash table of node
// pointers. A search keeps up to millions of nodes; with one heap block per vector of each node,
// freeing them took seconds after a search that ended at its deadline (stress seed 661: 1.1 s
// for 333,605 nodes on a loaded machine) and malloc was a third of the search's time. Here a
// search frees a few large blocks, and the stages of one finish (lacam_finish.cpp) reuse them:
// fresh blocks for every stage cost page faults (warehouse-10-20-10-2-1 random-7, N=500: the
// finishing search took 605 ms instead of 287 ms: the blocks of each search were fresh pages).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tracs/lacam.hpp"

namespace tracs::lacam {

// Hands out runs of `count` elements from blocks of at least `block` elements. Nothing is
// freed before the arena is; elements are left uninitialised for the caller to fill.
template <class T>
class BlockArena {
 public:
  explicit BlockArena(std::size_t block) : block_(block) {}

  T* take(std::size_t count) {
    if (open_ == 0 || used_ + count > blocks_[open_ - 1].size) open_next(count);
    T* p = blocks_[open_ - 1].data.get() + used_;
    used_ += count;
    return p;
  }
  // Everything handed out is free again; the blocks stay for the next search.
  void reset() {
    open_ = 0;
    used_ = 0;
    bytes_ = 0;
  }
  // Bytes of the blocks in use since the last reset.
  std::size_t bytes() const { return bytes_; }

 private:
  struct Block {
    std::unique_ptr<T[]> data;
    std::size_t size = 0;
  };
  // The next kept block, or a new one (in place of a kept block too small for `count`).
  void open_next(std::size_t count) {
    const std::size_t size = std::max(block_, count);
    if (open_ == blocks_.size()) {
      blocks_.push_back({std::unique_ptr<T[]>(new T[size]), size});
    } else if (blocks_[open_].size < count) {
      blocks_[open_] = {std::unique_ptr<T[]>(new T[size]), size};
    }
    bytes_ += blocks_[open_].size * sizeof(T);
    ++open_;
    used_ = 0;
  }

  std::size_t block_;
  std::size_t open_ = 0;  // blocks in use since the last reset; the last of them is filling
  std::size_t used_ = 0, bytes_ = 0;
  std::vector<Block> blocks_;
};

// Open addressing with linear probing over pointers to nodes that carry their key (`key`) and
// their configuration (`config`, `size` cells); at most half full.
template <class Node>
class NodeTable {
 public:
  Node* find(const std::int32_t* config, std::size_t size, std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = key & mask(); slots_[i] != nullptr; i = (i + 1) & mask()) {
      const Node* n = slots_[i];
      if (n->key == key && std::equal(config, config + size, n->config)) return slots_[i];
    }
    return nullptr;
  }
  void insert(Node* node) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    place(node);
    ++count_;
  }
  std::size_t bytes() const { return slots_.size() * sizeof(Node*); }
  void clear() {
    std::fill(slots_.begin(), slots_.end(), nullptr);
    count_ = 0;
  }

 private:
  std::size_t mask() const { return slots_.size() - 1; }
  void place(Node* node) {
    std::size_t i = node->key & mask();
    while (slots_[i] != nullptr) i = (i + 1) & mask();
    slots_[i] = node;
  }
  void grow() {
    std::vector<Node*> old(std::max<std::size_t>(1024, 2 * slots_.size()), nullptr);
    old.swap(slots_);
    for (Node* n : old) {
      if (n != nullptr) place(n);
    }
  }

  std::vector<Node*> slots_;
  std::size_t count_ = 0;
};

// An array that grows in fixed chunks, kept across clear(). A doubling vector copied the whole
// constraint pool on growth: at 512 MB that one copy, with the page faults of a fresh 1 GB,
// took about a second past the deadline (stress seed 525, killed as hung).
template <class T>
class ChunkedPool {
 public:
  static constexpr std::size_t kShift = 16;
  static constexpr std::size_t kChunk = std::size_t{1} << kShift;

  std::size_t size() const { return size_; }
  T& operator[](std::size_t k) { return chunks_[k >> kShift][k & (kChunk - 1)]; }
  const T& operator[](std::size_t k) const { return chunks_[k >> kShift][k & (kChunk - 1)]; }
  void push_back(const T& x) {
    if ((size_ >> kShift) == chunks_.size()) chunks_.push_back(std::make_unique<T[]>(kChunk));
    (*this)[size_++] = x;
  }
  void clear() { size_ = 0; }
  // Bytes of the chunks in use since the last clear().
  std::size_t bytes() const { return ((size_ + kChunk - 1) >> kShift) * kChunk * sizeof(T); }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

// A constraint node: "robot `who` goes to `where`", on top of its parent's constraints (a
// node's root constraint has who = -1: none). Kept in one pool as a linked list, so a child
// costs 20 bytes instead of a copy of all its pins; `next` links the constraints a node still
// has to try, breadth first.
struct Constraint {
  std::int32_t parent = -1;
  std::int32_t who = -1;
  std::int32_t where = -1;
  std::int32_t depth = 0;
  std::int32_t next = -1;
};

// A high-level node: a configuration, how it was reached, and the constraints still to try.
// Its arrays live in the store's arenas, so the node itself owns no memory.
struct Node {
  const std::int32_t* config = nullptr;  // one cell per robot
  const float* priority = nullptr;       // one per robot
  const std::int32_t* order = nullptr;   // robots that still move, highest priority first
  std::int32_t order_size = 0;
  std::int32_t next = -1, last = -1;  // constraints still to try (pool ids), first and last
  Node* parent = nullptr;
  std::int64_t depth = 0;
  std::uint64_t key = 0;  // hash of config
};

// Everything a search allocates per node. One store serves searches one after another.
struct Store {
  BlockArena<Node> nodes{4096};
  BlockArena<std::int32_t> cells{1 << 18};  // configurations and orders
  BlockArena<float> priorities{1 << 17};
  NodeTable<Node> seen;
  ChunkedPool<Constraint> pool;

  void reset() {
    nodes.reset();
    cells.reset();
    priorities.reset();
    seen.clear();
    pool.clear();
  }
  std::size_t bytes() const {
    return nodes.bytes() + cells.bytes() + priorities.bytes() + seen.bytes() + pool.bytes();
  }
};

}  // namespace tracs::lacam

namespace tracs {
// lacam_solve and finish_with_lacam (lacam.hpp) in a store that the caller keeps and passes
// from one search to the next: the planner keeps one for all the searches of a solve().
LacamResult lacam_solve_in(lacam::Store& store, const RoutingGraph& graph, const std::vector<Cell>& starts,
                           const std::vector<Cell>& goals, const LacamOptions& options,
                           const Termination& stop);
FinishReport finish_with_lacam_in(lacam::Store& store, const RoutingGraph& graph,
                                  const std::vector<Cell>& goals, std::vector<std::vector<Cell>>& paths,
                                  const LacamOptions& options, const Termination& stop);
}  // namespace tracs
