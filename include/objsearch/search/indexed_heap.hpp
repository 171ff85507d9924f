#pragma once
// A 4-ary min-heap of node indices and their keys with a position map, so a
// node's key can be lowered in place (decrease-key) instead of pushing
// duplicates.
#include <algorithm>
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
  const Key& top_key() const { return heap_.front().key; }
  std::int32_t top() const { return heap_.front().node; }

  /// Inserts `node` or moves it to `key` (up or down).
  void push_or_update(std::int32_t node, const Key& key) {
    if (node >= static_cast<std::int32_t>(pos_.size())) pos_.resize(node + 1, kAbsent);
    if (pos_[node] == kAbsent) {
      heap_.push_back(Entry{key, node});
      sift_up(static_cast<std::int32_t>(heap_.size()) - 1);
    } else {
      const std::int32_t i = pos_[node];
      const bool up = key < heap_[i].key;
      heap_[i].key = key;
      if (up) sift_up(i);
      else sift_down(i);
    }
  }
  std::int32_t pop() {
    const std::int32_t node = heap_.front().node;
    pos_[node] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_.front() = last;
      sift_down(0);
    }
    return node;
  }
  void clear() {
    for (const Entry& e : heap_) pos_[e.node] = kAbsent;
    heap_.clear();
  }
  /// The nodes in OPEN, in heap order.
  std::vector<std::int32_t> items() const {
    std::vector<std::int32_t> nodes;
    nodes.reserve(heap_.size());
    for (const Entry& e : heap_) nodes.push_back(e.node);
    return nodes;
  }
  std::size_t memory_bytes() const {
    return heap_.capacity() * sizeof(Entry) + pos_.capacity() * sizeof(std::int32_t);
  }
  /// What the growths that are near would add (growth_bytes.hpp).
  std::size_t growth_bytes() const { return vector_growth_bytes(heap_) + vector_growth_bytes(pos_); }

 private:
  // The key rides in the heap beside its node: a sift compares entries
  // next to each other instead of reading each node's key elsewhere.
  struct Entry {
    Key key;
    std::int32_t node;
  };
  // Four children a node: half the depth of a binary heap, the children
  // of one node side by side.
  static constexpr std::int32_t kArity = 4;

  void sift_up(std::int32_t i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::int32_t parent = (i - 1) / kArity;
      if (!(e.key < heap_[parent].key)) break;
      heap_[i] = heap_[parent];
      pos_[heap_[i].node] = i;
      i = parent;
    }
    heap_[i] = e;
    pos_[e.node] = i;
  }
  void sift_down(std::int32_t i) {
    const Entry e = heap_[i];
    const std::int32_t n = static_cast<std::int32_t>(heap_.size());
    for (;;) {
      const std::int32_t first = kArity * i + 1;
      if (first >= n) break;
      std::int32_t best = first;
      for (std::int32_t c = first + 1; c < std::min(n, first + kArity); ++c)
        if (heap_[c].key < heap_[best].key) best = c;
      if (!(heap_[best].key < e.key)) break;
      heap_[i] = heap_[best];
      pos_[heap_[i].node] = i;
      i = best;
    }
    heap_[i] = e;
    pos_[e.node] = i;
  }

  std::vector<Entry> heap_;
  std::vector<std::int32_t> pos_;
};

}  // namespace objsearch::detail
