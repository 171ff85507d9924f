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
  cache_.clear();
}

std::size_t ArrivalBound::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (double w : k.w) {
    std::uint64_t bits;
    std::memcpy(&bits, &w, sizeof bits);
    h = mix64(h ^ bits);
  }
  return static_cast<std::size_t>(h);
}

void ArrivalBound::onward(const double* weight, Onward& out) const {
  // The nodes with weight, compacted.
  int kp[kMaxNodes], index[kMaxNodes];
  double w[kMaxNodes];
  int m = 0;
  for (int i = 0; i < n_; ++i) {
    out.onward[i] = kInf;
    if (weight[i] > 0) kp[m] = kps_[i], w[m] = weight[i], index[m] = i, ++m;
  }
  if (m == 0) return;
  // g[R * m + t]: least cost of reaching every node of R from t (t not in
  // R), each leg costing the weight of R not yet reached times its travel.
  const std::size_t subsets = std::size_t{1} << m;
  table_.assign(subsets * m, kInf);
  double* g = table_.data();
  std::vector<double> left(subsets, 0.0);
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
  for (int u = 0; u < m; ++u) out.onward[index[u]] = g[(all & ~(std::size_t{1} << u)) * m + u];
}

double ArrivalBound::first_leg(int at, const double* weight, const Onward& o) const {
  double total = 0;
  for (int i = 0; i < n_; ++i) total += weight[i];
  if (!(total > 0)) return 0.0;
  double best = kInf;
  for (int i = 0; i < n_; ++i)
    if (weight[i] > 0) best = std::min(best, total * travel_[at][kps_[i]] + o.onward[i]);
  return best;
}

double ArrivalBound::value(int at, const double* weight) const {
  if (n_ == 0) return 0.0;
  Key key{};
  for (int i = 0; i < n_; ++i) key.w[i] = weight[i] > 0 && kps_[i] != at ? weight[i] : 0.0;
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    if (cache_.size() >= kCacheEntries) cache_.clear();
    Onward o;
    onward(key.w, o);
    it = cache_.emplace(key, o).first;
  }
  return first_leg(at, key.w, it->second);
}

double ArrivalBound::onward_min(const double* weight) const {
  if (n_ == 0) return 0.0;
  Key key{};
  bool any = false;
  for (int i = 0; i < n_; ++i) key.w[i] = weight[i] > 0 ? weight[i] : 0.0, any = any || weight[i] > 0;
  if (!any) return 0.0;
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    if (cache_.size() >= kCacheEntries) cache_.clear();
    Onward o;
    onward(key.w, o);
    it = cache_.emplace(key, o).first;
  }
  double best = kInf;
  for (int i = 0; i < n_; ++i)
    if (key.w[i] > 0) best = std::min(best, it->second.onward[i]);
  return best;
}

double ArrivalBound::solve(int at, const double* weight) const {
  double w[kMaxNodes] = {0};
  for (int i = 0; i < n_; ++i) w[i] = weight[i] > 0 && kps_[i] != at ? weight[i] : 0.0;
  Onward o;
  onward(w, o);
  return first_leg(at, w, o);
}

}  // namespace objsearch::omega2::detail
