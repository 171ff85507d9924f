#pragma once
// The one 64-bit mixer (splitmix64's finaliser) and what is built on it: a
// small portable generator and independent seeds for numbered streams. The
// same values on every platform (no std distributions), so seeded results
// are reproducible everywhere.
#include <cstdint>

namespace objsearch {

inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

/// splitmix64's finaliser: a strong mixer for hashing packed states and
/// deriving seeds.
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

/// A seed for stream `stream` of a run seeded with `seed`.
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return mix64(seed + kGoldenGamma * (stream + 1));
}

/// splitmix64: a small generator with a 64-bit state.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return mix64(state_ += kGoldenGamma); }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  ///< [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }                 ///< [lo, hi)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }       ///< [0, n)
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

}  // namespace objsearch
