#pragma once
// The travel share of the weight behind containers, bounded by the order of
// first arrivals (docs/omega2.md, "A: first arrivals"). A container's
// remaining weight is revealed only after the robot's next arrival at its
// key-place (none if the robot stands there), so in any plan it waits at
// least for the travel up to that arrival. The least sum of weight x travel
// to the first arrival, over every order of the pending key-places
// (dynamic programming over the visited subsets, like a minimum-latency
// tour), bounds that share from below: detours and manipulation only add
// time (triangle inequality). It is the exact cost-to-go of a relaxed
// problem (travel only, each node's weight seen on its first arrival), so
// it is consistent. The dynamic program runs backwards from the last
// arrival, so its result for a weight vector serves every robot key-place:
// the search meets the same container progress under many positions and
// viewpoint sets, and the cache keeps, per weight vector, the cost onwards
// from each first node.
// Internal to Omega^2.
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "objsearch/search/worker_slot.hpp"

namespace objsearch::omega2::detail {

class ArrivalBound {
 public:
  /// At most this many nodes (key-places with container weight): each
  /// evaluation not in the cache costs 2^n x n^2 steps.
  static constexpr int kMaxNodes = 12;

  /// `nodes`: the key-places tracked (at most kMaxNodes); `travel` K x K,
  /// shortest ways (obeying the triangle inequality).
  void build(int K, const std::vector<std::vector<double>>& travel, const std::vector<int>& nodes);
  bool active() const { return n_ > 0; }
  int size() const { return n_; }
  /// The node of key-place k, -1 if untracked.
  int node_of(int k) const { return node_of_.empty() ? -1 : node_of_[k]; }

  /// Least sum, over the nodes with weight > 0 other than the robot's, of
  /// weight[i] x the travel until the robot first reaches node i, over
  /// every order of first arrivals.
  double value(int at, const double* weight) const;
  /// The least cost of the arrivals after the first one, over every node
  /// with weight that may come first: min over such i of onward(i) (0 when
  /// no node has weight). The robot's node is not special here.
  double onward_min(const double* weight) const;
  /// The same without the cache (the tests compare it with brute force).
  double solve(int at, const double* weight) const;
  /// Before two search threads evaluate it (worker_slot.hpp): a memo both
  /// share, insert-only and of fixed size (kCacheEntries); past it each
  /// thread's own cache takes the rest. Without it each thread's misses
  /// repeat the other's (generated Merom1: twice the dynamic programs).
  void share_memo() const;

 private:
  /// onward[i] (n_ values): the least cost of the arrivals after a first
  /// one at node i (infinite unless node i has weight).
  void onward(const double* weight, double* out) const;
  double first_leg(int at, const double* weight, const double* onward) const;
  /// The onward values of weight vector `key` (n_ values), from the cache
  /// or computed into it; valid until the next call.
  const double* cached_onward(const double* key) const;
  std::uint64_t hash(const double* key) const;
  /// Cached values; cleared when it reaches kCacheEntries (memory stays bounded).
  static constexpr std::size_t kCacheEntries = std::size_t{1} << 19;

  int n_ = 0;
  std::vector<int> kps_, node_of_;
  std::vector<std::vector<double>> travel_;
  std::vector<double> to_node_;  ///< [k * n_ + i]: travel_[k][kps_[i]], flat for first_leg
  // The cache, open addressing with linear probing (it was a node-based
  // map: its hashing and lookups were a third of the search's time). A
  // slot holds the key's hash tag and its entry + 1 (0: empty); an entry
  // is 2 n_ doubles in entries, the key then its onward values, so a hit
  // reads one slot and one contiguous entry. One cache per search thread
  // (worker_slot.hpp); the last key looked up is kept in front (a state's
  // successors that move between viewpoints share their weight vector).
  struct Slot {
    std::uint32_t tag = 0, entry = 0;
  };
  struct alignas(64) Cache {  // a cache line each: the threads write their own
    std::vector<Slot> slots;      ///< a power of two, at most half full
    std::vector<double> entries;  ///< entry e at [e * 2 n_, (e + 1) * 2 n_)
    std::size_t count = 0;
    const double* last = nullptr;     ///< the entry of the last lookup, until the next one
    std::vector<double> table, left;  ///< the DP's scratch, 2^n x n and 2^n
  };
  Cache& cache() const { return caches_[search_slot]; }
  mutable Cache caches_[kSearchSlots];
  // share_memo's: a slot holds tag << 32 | entry + 1 (0: empty), set once by
  // a compare-exchange after its entry is written; entries are claimed by
  // a counter and never move. Two threads missing the same key may both
  // store it (the same values).
  struct Shared {
    std::unique_ptr<std::atomic<std::uint64_t>[]> slots;
    std::unique_ptr<double[]> entries;
    std::size_t mask = 0;
    alignas(64) std::atomic<std::size_t> count{0};
  };
  const double* shared_onward(Shared& s, std::uint64_t h, const double* key) const;
  mutable std::unique_ptr<Shared> shared_;
};

}  // namespace objsearch::omega2::detail
