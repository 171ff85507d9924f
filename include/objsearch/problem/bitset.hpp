#pragma once
// A small dynamic bitset over object indices, for the problem-level model.
// Planners pack their own fixed-width states; this one favours clarity.
#include <cstdint>
#include <vector>

namespace objsearch {

class Bitset {
 public:
  Bitset() = default;
  explicit Bitset(int bits) : words_((bits + 63) / 64, 0) {}
  void set(int i) { words_[i >> 6] |= (std::uint64_t{1} << (i & 63)); }
  bool test(int i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  bool none() const {
    for (std::uint64_t w : words_) if (w) return false;
    return true;
  }
  int count() const {
    int c = 0;
    for (std::uint64_t w : words_) c += __builtin_popcountll(w);
    return c;
  }
  /// Every bit of *this is set in `other`.
  bool subset_of(const Bitset& other) const {
    for (std::size_t i = 0; i < words_.size(); ++i)
      if (words_[i] & ~other.words_[i]) return false;
    return true;
  }
  Bitset& operator|=(const Bitset& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] |= o.words_[i];
    return *this;
  }
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t b = words_[w]; b; b &= b - 1) f(static_cast<int>(w * 64 + __builtin_ctzll(b)));
  }
  bool operator==(const Bitset& o) const { return words_ == o.words_; }
  bool operator<(const Bitset& o) const { return words_ < o.words_; }
  const std::vector<std::uint64_t>& words() const { return words_; }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace objsearch
