#include "arrival_bound.hpp"

#include <algorithm>
#include <limits>

#include "objsearch/error.hpp"
#include "objsearch/random.hpp"

namespace objsearch::omega2::detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void ArrivalBound::build(int K, const std::vector<std::vector<double>>& travel, const std::vector<int>& nodes) {
  if (static_cast<int>(nodes.size()) > kMaxNodes) throw Error("ArrivalBound: too many nodes");
  n_ = static_cast<int>(nodes.size());
  kps_ = nodes;
  node_of_.assign(K, -1);
  for (int i = 0; i < n_; ++i) node_of_[nodes[i]] = i;
  travel_ = travel;
  to_node_.resize(static_cast<std::size_t>(K) * n_);
  for (int k = 0; k < K; ++k)
    for (int i = 0; i < n_; ++i) to_node_[static_cast<std::size_t>(k) * n_ + i] = travel[k][nodes[i]];
  for (Cache& c : caches_) c = Cache{std::vector<Slot>(std::size_t{1} << 12), {}, 0, nullptr, {}, {}};
  shared_.reset();
}

void ArrivalBound::share_memo() const {
  if (shared_ || n_ == 0) return;
  auto s = std::make_unique<Shared>();
  s->slots.reset(new std::atomic<std::uint64_t>[2 * kCacheEntries]());
  s->entries.reset(new double[kCacheEntries * 2 * static_cast<std::size_t>(n_)]);
  s->mask = 2 * kCacheEntries - 1;
  shared_ = std::move(s);
}

std::uint64_t ArrivalBound::hash(const double* key) const {
  // One multiply a weight (each step a bijection of h, so keys differing in
  // one weight never collide before the finaliser), one mix64 at the end:
  // a twelfth of the mixing of a mix64 per weight.
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (int i = 0; i < n_; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &key[i], sizeof bits);
    h = (h ^ bits) * 0xff51afd7ed558ccdULL;
  }
  return mix64(h);
}

namespace {
/// Bitwise equality of n doubles (keys hold no -0 or NaN), inline: a libc
/// memcmp call per hit cost as much as the rest of the probe.
bool same_key(const double* a, const double* b, std::size_t n) {
  std::uint64_t diff = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t x, y;
    std::memcpy(&x, &a[i], sizeof x);
    std::memcpy(&y, &b[i], sizeof y);
    diff |= x ^ y;
  }
  return diff == 0;
}
}  // namespace

const double* ArrivalBound::shared_onward(Shared& s, std::uint64_t h, const double* key) const {
  const std::size_t n = static_cast<std::size_t>(n_);
  const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32);
  for (std::size_t i = h & s.mask;; i = (i + 1) & s.mask) {
    const std::uint64_t v = s.slots[i].load(std::memory_order_acquire);
    if (!v) break;
    if (static_cast<std::uint32_t>(v >> 32) != tag) continue;
    const double* e = s.entries.get() + (static_cast<std::uint32_t>(v) - 1) * 2 * n;
    if (same_key(e, key, n)) return e;
  }
  if (s.count.load(std::memory_order_relaxed) >= kCacheEntries) return nullptr;
  const std::size_t index = s.count.fetch_add(1, std::memory_order_relaxed);
  if (index >= kCacheEntries) return nullptr;
  double* e = s.entries.get() + index * 2 * n;
  std::memcpy(e, key, n * sizeof(double));
  onward(e, e + n);
  // Published after it is written; at most kCacheEntries of the 2 x that
  // many slots are ever taken, so a free one is always found.
  const std::uint64_t v = std::uint64_t{tag} << 32 | (index + 1);
  for (std::size_t i = h & s.mask;; i = (i + 1) & s.mask) {
    std::uint64_t empty = 0;
    if (s.slots[i].compare_exchange_strong(empty, v, std::memory_order_release, std::memory_order_relaxed)) break;
  }
  return e;
}

const double* ArrivalBound::cached_onward(const double* key) const {
  Cache& c = cache();
  const std::size_t n = static_cast<std::size_t>(n_), bytes = n * sizeof(double);
  if (c.last && same_key(c.last, key, n)) return c.last + n;
  const std::uint64_t h = hash(key);
  if (shared_)
    if (const double* e = shared_onward(*shared_, h, key)) {
      c.last = e;
      return e + n;
    }
  const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32);
  std::size_t mask = c.slots.size() - 1, i = h & mask;
  for (; c.slots[i].entry; i = (i + 1) & mask)
    if (c.slots[i].tag == tag) {
      const double* e = c.entries.data() + (c.slots[i].entry - 1) * 2 * n;
      if (same_key(e, key, n)) {
        c.last = e;
        return e + n;
      }
    }
  if (c.count >= kCacheEntries) {
    std::fill(c.slots.begin(), c.slots.end(), Slot{});
    c.entries.clear();
    c.count = 0;
    i = h & mask;
  } else if (2 * (c.count + 1) > c.slots.size()) {
    // Double the slots, re-placing every entry by its key's hash.
    c.slots.assign(2 * c.slots.size(), Slot{});
    mask = c.slots.size() - 1;
    for (std::size_t e = 0; e < c.count; ++e) {
      const std::uint64_t he = hash(c.entries.data() + e * 2 * n);
      std::size_t j = he & mask;
      while (c.slots[j].entry) j = (j + 1) & mask;
      c.slots[j] = Slot{static_cast<std::uint32_t>(he >> 32), static_cast<std::uint32_t>(e + 1)};
    }
    for (i = h & mask; c.slots[i].entry; i = (i + 1) & mask) {
    }
  }
  c.slots[i] = Slot{tag, static_cast<std::uint32_t>(c.count + 1)};
  c.entries.resize((c.count + 1) * 2 * n);
  double* e = c.entries.data() + c.count * 2 * n;
  ++c.count;
  c.last = e;  // entries may have moved: the last entry is this one
  std::memcpy(e, key, bytes);
  onward(e, e + n);
  return e + n;
}

void ArrivalBound::onward(const double* weight, double* out) const {
  // The nodes with weight, compacted.
  int kp[kMaxNodes], index[kMaxNodes];
  double w[kMaxNodes];
  int m = 0;
  for (int i = 0; i < n_; ++i) {
    out[i] = kInf;
    if (weight[i] > 0) kp[m] = kps_[i], w[m] = weight[i], index[m] = i, ++m;
  }
  if (m == 0) return;
  // g[R * m + t]: least cost of reaching every node of R from t (t not in
  // R), each leg costing the weight of R not yet reached times its travel.
  const std::size_t subsets = std::size_t{1} << m;
  Cache& c = cache();
  c.table.assign(subsets * m, kInf);
  double* g = c.table.data();
  c.left.assign(subsets, 0.0);
  double* left = c.left.data();
  for (std::size_t R = 1; R < subsets; ++R) left[R] = left[R & (R - 1)] + w[__builtin_ctzll(R)];
  for (int t = 0; t < m; ++t) g[t] = 0.0;
  for (std::size_t R = 1; R < subsets; ++R)
    for (int t = 0; t < m; ++t) {
      if (R >> t & 1) continue;
      double best = kInf;
      for (std::size_t b = R; b; b &= b - 1) {
        const int u = __builtin_ctzll(b);
        best = std::min(best, left[R] * travel_[kp[t]][kp[u]] + g[(R & ~(std::size_t{1} << u)) * m + u]);
      }
      g[R * m + t] = best;
    }
  const std::size_t all = subsets - 1;
  for (int u = 0; u < m; ++u) out[index[u]] = g[(all & ~(std::size_t{1} << u)) * m + u];
}

double ArrivalBound::first_leg(int at, const double* weight, const double* o) const {
  double total = 0;
  for (int i = 0; i < n_; ++i) total += weight[i];
  if (!(total > 0)) return 0.0;
  double best = kInf;
  const double* to = &to_node_[static_cast<std::size_t>(at) * n_];
  for (int i = 0; i < n_; ++i)
    if (weight[i] > 0) best = std::min(best, total * to[i] + o[i]);
  return best;
}

double ArrivalBound::value(int at, const double* weight) const {
  if (n_ == 0) return 0.0;
  double key[kMaxNodes];
  for (int i = 0; i < n_; ++i) key[i] = weight[i] > 0 ? weight[i] : 0.0;
  if (at >= 0 && node_of_[at] >= 0) key[node_of_[at]] = 0.0;  // the robot's node: nothing to wait for
  return first_leg(at, key, cached_onward(key));
}

double ArrivalBound::onward_min(const double* weight) const {
  if (n_ == 0) return 0.0;
  double key[kMaxNodes];
  bool any = false;
  for (int i = 0; i < n_; ++i) key[i] = weight[i] > 0 ? weight[i] : 0.0, any = any || weight[i] > 0;
  if (!any) return 0.0;
  const double* o = cached_onward(key);
  double best = kInf;
  for (int i = 0; i < n_; ++i)
    if (key[i] > 0) best = std::min(best, o[i]);
  return best;
}

double ArrivalBound::solve(int at, const double* weight) const {
  double w[kMaxNodes] = {0};
  for (int i = 0; i < n_; ++i) w[i] = weight[i] > 0 && kps_[i] != at ? weight[i] : 0.0;
  double o[kMaxNodes];
  onward(w, o);
  return first_leg(at, w, o);
}

}  // namespace objsearch::omega2::detail
