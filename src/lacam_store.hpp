// Storage for LaCAM's search (lacam.cpp): blocks that never move, and a hash table of node
// pointers. A search keeps up to millions of nodes; with one heap block per vector of each node,
// freeing them took seconds after a search that ended at its deadline (stress seed 661: 1.1 s
// for 333,605 nodes on a loaded machine) and malloc was a third of the search's time. Here a
// search frees a few large blocks.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace tracs::lacam {

// Hands out runs of `count` elements from blocks of at least `block` elements. Nothing is
// freed before the arena is; elements are left uninitialised for the caller to fill.
template <class T>
class BlockArena {
 public:
  explicit BlockArena(std::size_t block) : block_(block) {}

  T* take(std::size_t count) {
    if (blocks_.empty() || used_ + count > capacity_) {
      capacity_ = std::max(block_, count);
      blocks_.emplace_back(new T[capacity_]);
      bytes_ += capacity_ * sizeof(T);
      used_ = 0;
    }
    T* p = blocks_.back().get() + used_;
    used_ += count;
    return p;
  }
  std::size_t bytes() const { return bytes_; }

 private:
  std::size_t block_;
  std::size_t capacity_ = 0, used_ = 0, bytes_ = 0;
  std::vector<std::unique_ptr<T[]>> blocks_;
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

}  // namespace tracs::lacam
