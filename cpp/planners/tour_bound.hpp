#pragma once
// Private to the planners: an exact minimum-latency table for revealing
// groups of cells by travel alone (docs/omega2.md, "tight").
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "../detail/pipelined.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::search_bounds {

/// Bytes a table over m key-places holds while it is built.
inline std::size_t table_bytes(int m) {
  return (std::size_t{1} << m) * (static_cast<std::size_t>(m) * sizeof(double) + 2 * sizeof(double) + 2 * sizeof(int));
}

/// The most key-places (at most `max_size`) a table may use so that
/// `tables` of them take no more than half the memory limit (the other half
/// is the search's). Fewer key-places weaken the bound, never its validity.
inline int table_size_within(const Termination& termination, int max_size, int tables) {
  if (!termination.memory_limit_bytes) return max_size;
  int m = max_size;
  while (m > 0 && static_cast<double>(tables) * static_cast<double>(table_bytes(m)) >
                      0.5 * static_cast<double>(termination.memory_limit_bytes))
    --m;
  return m;
}

/// An open group for the table: revealed on the first arrival at any
/// key-place of `keyplaces` (a bit set).
struct TourGroup {
  std::uint64_t keyplaces;
  double weight;
};

/// The least sum of (unrevealed weight x travel time) to reveal every open
/// group whose key-places all lie in a given set, standing at a key-place
/// with a given set done, if the robot did nothing but travel: dynamic
/// programming over the subsets of the key-places those groups use, built
/// once per problem (2^m x m entries; not built above `max_size` of them).
/// A lower bound on those groups' share of the cost of any plan: the
/// robot's route visits the key-places in some order, manipulation only
/// delays it, and travel obeys the triangle inequality (detours cost no
/// less than direct legs). Consistent: one travel step lowers it by at most
/// the covered weight still unrevealed times the step's time.
class TourBound {
 public:
  /// Covers the groups whose key-places are all in `allowed`, with
  /// `travel` (K x K, obeying the triangle inequality) between key-places.
  /// Returns whether the table was built (false: no such group, more
  /// than `max_size` key-places among them, or `stop` said stop while it
  /// was built: a big table takes a fraction of a second). `threads` (at
  /// most 2 used): the same table, filled by two threads at once.
  bool build(int K, const std::vector<std::vector<double>>& travel, const std::vector<TourGroup>& groups,
             std::uint64_t allowed, int max_size, const Termination* stop = nullptr, int threads = 1) {
    travel_ = &travel;
    std::uint64_t used = 0;
    for (const TourGroup& g : groups)
      if (!(g.keyplaces & ~allowed)) used |= g.keyplaces;
    for (int k = 0; k < 64; ++k) bit_[k] = -1;
    kps_.clear();
    for (int k = 0; k < K; ++k)
      if (used >> k & 1) {
        bit_[k] = static_cast<int>(kps_.size());
        kps_.push_back(k);
      }
    covers_.assign(groups.size(), 0);
    const int m = static_cast<int>(kps_.size());
    active_ = false;
    auto give_up = [&] {
      active_ = false;
      for (int k = 0; k < 64; ++k) bit_[k] = -1;
      kps_.clear();
      std::fill(covers_.begin(), covers_.end(), 0);
      std::vector<double>().swap(left_);
      std::vector<int>().swap(count_);
      cost_.reset();
      return false;
    };
    if (m == 0 || m > max_size) return give_up();
    if (stop && stop->check_now() != StopReason::none) return give_up();
    active_ = true;
    const std::size_t full = std::size_t{1} << m;
    // Weight and count of the covered groups inside each key-place set; the
    // unrevealed ones of a done set are those inside its complement.
    std::vector<double> inside(full, 0.0);
    std::vector<int> inside_count(full, 0);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (groups[g].keyplaces & ~allowed) continue;
      covers_[g] = 1;
      std::size_t mask = 0;
      for (std::uint64_t b = groups[g].keyplaces; b; b &= b - 1) mask |= std::size_t{1} << bit_[__builtin_ctzll(b)];
      inside[mask] += groups[g].weight;
      inside_count[mask] += 1;
    }
    for (int i = 0; i < m; ++i)
      for (std::size_t set = 0; set < full; ++set)
        if (set >> i & 1) {
          inside[set] += inside[set ^ (std::size_t{1} << i)];
          inside_count[set] += inside_count[set ^ (std::size_t{1} << i)];
        }
    left_.resize(full);
    count_.resize(full);
    for (std::size_t set = 0; set < full; ++set) {
      left_[set] = inside[(full - 1) ^ set];
      count_[set] = inside_count[(full - 1) ^ set];
    }
    // Not zero-filled: the loop writes every entry it reads (a set's row
    // for the key-places in it), so pages are touched while it polls
    // rather than all at once before it (190 MB at m = 20).
    if (stop && stop->check_now() != StopReason::none) return give_up();
    cost_.reset(new double[full * m]);
    // Distances between the table's key-places, row-major, for a tight inner loop.
    std::vector<double> d(static_cast<std::size_t>(m) * m);
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) d[j * m + k] = travel[kps_[j]][kps_[k]];
    // Backwards over the sets (a set reads the sets of one more key-place),
    // on two threads in halves by the highest key-place (fill_backwards).
    const bool done = objsearch::detail::fill_backwards(
        2, full / 2, threads, stop, [&](std::size_t lo, std::size_t hi) {
          double next_cost[64];
          int out[64];
          for (std::size_t set = hi; set-- > lo;) {
            if (count_[set] == 0) {  // nothing left to reveal: no cost from here
              std::fill(&cost_[set * m], &cost_[set * m] + m, 0.0);
              continue;
            }
            // The key-places outside the set and the cost-to-go after
            // stepping to each, gathered once per set (not once per (j, k)).
            int r = 0;
            for (int k = 0; k < m; ++k)
              if (!(set >> k & 1)) {
                out[r] = k;
                next_cost[r++] = cost_[(set | (std::size_t{1} << k)) * m + k];
              }
            const double w = left_[set];
            for (int j = 0; j < m; ++j) {
              if (!(set >> j & 1)) continue;
              const double* row = &d[static_cast<std::size_t>(j) * m];
              double best = kInf;
              for (int i = 0; i < r; ++i) best = std::min(best, w * row[out[i]] + next_cost[i]);
              cost_[set * m + j] = best;
            }
          }
        });
    if (!done) return give_up();
    return true;
  }

  bool active() const { return active_; }
  /// The key-place's index in the table, -1 if the table does not use it.
  int bit(int k) const { return bit_[k]; }
  /// Whether open group g is accounted for by the table.
  bool covers(std::size_t g) const { return active_ && covers_[g]; }

  /// The bound standing at `at` with `done`: key-places every group of
  /// which is revealed (any group with no key-place in `done` must be
  /// unrevealed, else the value is not a bound).
  double value(int at, std::uint64_t done) const {
    const int m = static_cast<int>(kps_.size());
    std::size_t set = 0;
    for (int j = 0; j < m; ++j)
      if (done >> kps_[j] & 1) set |= std::size_t{1} << j;
    if (count_[set] == 0) return 0.0;
    if (bit_[at] >= 0 && (set >> bit_[at] & 1)) return cost_[set * m + bit_[at]];
    double best = kInf;
    for (int k = 0; k < m; ++k) {
      if (set >> k & 1) continue;
      const std::size_t next = set | (std::size_t{1} << k);
      best = std::min(best, left_[set] * (*travel_)[at][kps_[k]] + cost_[next * m + k]);
    }
    return best;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>>* travel_ = nullptr;
  bool active_ = false;
  std::vector<int> kps_;
  int bit_[64];
  std::vector<char> covers_;   ///< per open group
  std::vector<double> left_;   ///< unrevealed covered weight per done subset
  std::vector<int> count_;     ///< unrevealed covered groups per done subset
  std::unique_ptr<double[]> cost_;  ///< [subset * m + j]: cost-to-go standing at kps_[j] in the subset
};

/// The key-places of `allowed` a table of at most `max_size` should use:
/// all the groups inside `allowed` use if they are few enough, else the
/// ones carrying most weight (each group's weight shared among its
/// key-places). Groups using a key-place left out are not covered (their
/// weight keeps the direct-travel bound).
inline std::uint64_t choose_keyplaces(int K, const std::vector<TourGroup>& groups, std::uint64_t allowed,
                                      int max_size) {
  std::uint64_t used = 0;
  std::vector<double> share(K, 0.0);
  for (const TourGroup& g : groups) {
    if (g.keyplaces & ~allowed) continue;
    used |= g.keyplaces;
    const double w = g.weight / __builtin_popcountll(g.keyplaces);
    for (std::uint64_t b = g.keyplaces; b; b &= b - 1) share[__builtin_ctzll(b)] += w;
  }
  if (__builtin_popcountll(used) <= max_size) return allowed;
  std::vector<int> order;
  for (int k = 0; k < K; ++k)
    if (used >> k & 1) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return share[a] > share[b]; });
  std::uint64_t chosen = 0;
  for (int i = 0; i < max_size && i < static_cast<int>(order.size()); ++i) chosen |= std::uint64_t{1} << order[i];
  return chosen;
}

}  // namespace objsearch::search_bounds
