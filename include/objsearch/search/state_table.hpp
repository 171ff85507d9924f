#pragma once
// Open-addressing hash table from a packed state to its node index. The
// states themselves live in the node pool; the table stores only indices.
#include <cstdint>
#include <vector>

namespace objsearch::detail {

class StateTable {
 public:
  static constexpr std::int32_t kEmpty = -1;

  explicit StateTable(std::size_t initial = 1024) { reset(initial); }

  /// Finds the node whose state equals the probe (`equal(node)` true), or
  /// returns kEmpty. `hash` is the probe's hash.
  template <class Equal>
  std::int32_t find(std::uint64_t hash, Equal&& equal) const {
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      std::int32_t n = slots_[i];
      if (n == kEmpty) return kEmpty;
      if (hashes_[i] == static_cast<std::uint32_t>(hash) && equal(n)) return n;
    }
  }

  /// Adds a node known to be absent.
  void insert(std::uint64_t hash, std::int32_t node) {
    if ((size_ + 1) * 10 > slots_.size() * 7) grow();
    place(hash, node);
    ++size_;
  }

  std::size_t size() const { return size_; }
  std::size_t memory_bytes() const { return slots_.capacity() * (sizeof(std::int32_t) + sizeof(std::uint32_t)); }
  /// What the next growth would add at its peak (the doubled table beside
  /// the old one) once it is near: within 1/16 of the slots of growing.
  std::size_t growth_bytes() const {
    return (size_ + slots_.size() / 16) * 10 > slots_.size() * 7 ? 2 * memory_bytes() : 0;
  }

 private:
  void reset(std::size_t capacity) {
    std::size_t c = 16;
    while (c < capacity) c <<= 1;
    slots_.assign(c, kEmpty);
    hashes_.assign(c, 0);
    mask_ = c - 1;
  }
  void place(std::uint64_t hash, std::int32_t node) {
    std::size_t i = hash & mask_;
    while (slots_[i] != kEmpty) i = (i + 1) & mask_;
    slots_[i] = node;
    hashes_[i] = static_cast<std::uint32_t>(hash);
  }
  /// Doubles the table. A slot is chosen by the hash's low bits, which
  /// hashes_ keeps (32 of them, more than any mask of int32 nodes uses), so
  /// the nodes' states are not read again.
  void grow() {
    std::vector<std::int32_t> old = std::move(slots_);
    std::vector<std::uint32_t> old_hashes = std::move(hashes_);
    reset(old.size() * 2);
    for (std::size_t i = 0; i < old.size(); ++i)
      if (old[i] != kEmpty) place(old_hashes[i], old[i]);
  }

  std::vector<std::int32_t> slots_;
  std::vector<std::uint32_t> hashes_;  // low 32 bits of the hash: most mismatches skip the state compare
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace objsearch::detail
