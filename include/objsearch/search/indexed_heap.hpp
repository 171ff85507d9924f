#pragma once
// A binary min-heap of node indices with a position map, so a node's key can
// be lowered in place (decrease-key) instead of pushing duplicates.
#include <cstdint>
#include <utility>
#include <vector>

#include "objsearch/search/growth_bytes.hpp"

namespace objsearch::detail {

template <class Key>
class IndexedHeap {
 public:
  static constexpr std::int32_t kAbsent = -1;

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(std::int32_t node) const {
    return node < static_cast<std::int32_t>(pos_.size()) && pos_[node] != kAbsent;
  }
  const Key& top_key() const { return keys_[heap_.front()]; }
  std::int32_t top() const { return heap_.front(); }

  /// Inserts `node` or moves it to `key` (up or down).
  void push_or_update(std::int32_t node, const Key& key) {
    if (node >= static_cast<std::int32_t>(pos_.size())) {
      pos_.resize(node + 1, kAbsent);
      keys_.resize(node + 1);
    }
    if (pos_[node] == kAbsent) {
      keys_[node] = key;
      pos_[node] = static_cast<std::int32_t>(heap_.size());
      heap_.push_back(node);
      sift_up(pos_[node]);
    } else {
      bool up = key < keys_[node];
      keys_[node] = key;
      if (up) sift_up(pos_[node]);
      else sift_down(pos_[node]);
    }
  }

  std::int32_t pop() {
    std::int32_t node = heap_.front();
    remove_at(0);
    return node;
  }

  void clear() {
    for (std::int32_t n : heap_) pos_[n] = kAbsent;
    heap_.clear();
  }
  const std::vector<std::int32_t>& items() const { return heap_; }
  std::size_t memory_bytes() const {
    return heap_.capacity() * sizeof(std::int32_t) + pos_.capacity() * sizeof(std::int32_t) +
           keys_.capacity() * sizeof(Key);
  }
  std::size_t growth_bytes() const { return vector_growth_bytes(heap_) + vector_growth_bytes(pos_) + vector_growth_bytes(keys_); }

 private:
  void remove_at(std::int32_t i) {
    std::int32_t node = heap_[i];
    pos_[node] = kAbsent;
    std::int32_t last = heap_.back();
    heap_.pop_back();
    if (i < static_cast<std::int32_t>(heap_.size())) {
      heap_[i] = last;
      pos_[last] = i;
      sift_down(i);
      sift_up(pos_[last]);
    }
  }
  void sift_up(std::int32_t i) {
    std::int32_t node = heap_[i];
    while (i > 0) {
      std::int32_t parent = (i - 1) / 2;
      if (!(keys_[node] < keys_[heap_[parent]])) break;
      heap_[i] = heap_[parent];
      pos_[heap_[i]] = i;
      i = parent;
    }
    heap_[i] = node;
    pos_[node] = i;
  }
  void sift_down(std::int32_t i) {
    std::int32_t node = heap_[i];
    const std::int32_t n = static_cast<std::int32_t>(heap_.size());
    for (;;) {
      std::int32_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && keys_[heap_[child + 1]] < keys_[heap_[child]]) ++child;
      if (!(keys_[heap_[child]] < keys_[node])) break;
      heap_[i] = heap_[child];
      pos_[heap_[i]] = i;
      i = child;
    }
    heap_[i] = node;
    pos_[node] = i;
  }

  std::vector<std::int32_t> heap_;
  std::vector<std::int32_t> pos_;
  std::vector<Key> keys_;
};

}  // namespace objsearch::detail
