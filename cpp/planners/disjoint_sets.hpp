#pragma once
// Disjoint sets over 0..n-1 (union-find with path halving): the planners'
// "what is tied to what" (Dogar's connected components, Omega^2's container
// groups). Internal to the planners.
#include <numeric>
#include <vector>

namespace objsearch::detail {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

}  // namespace objsearch::detail
