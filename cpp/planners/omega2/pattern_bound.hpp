#pragma once
// Chain containers solved exactly, travel and manipulation together
// (docs/omega2.md, "P: the containers exactly"). Keep only a pattern P of
// chain containers (one key-place, taken along their own plan a whole
// Sidney block at a time) and count only their weight: the least cost of
// that restricted problem from every (robot position, P's blocks done) is
// found once per problem by dynamic programming over P's progress vectors,
// like a pattern database. Any plan of the search, with every other step
// dropped, is a plan of the restricted problem whose P weight waits no
// longer (fewer steps, and travel shortcut by the triangle inequality), so
// the table bounds P's share of the cost from below; it is the exact
// cost-to-go of that relaxation, so it is consistent. Internal to Omega^2.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "objsearch/planners/omega2/hierarchy.hpp"
#include "objsearch/search/termination.hpp"
#include "sidney.hpp"

namespace objsearch::omega2::detail {

class PatternBound {
 public:
  /// Chooses P (chain containers, heaviest first, each while the table
  /// stays within `max_entries` values) and fills the table. Fewer than two
  /// containers fit: inactive (the other bounds already cover one).
  /// `blocks[c][0]`: container c's Sidney blocks from its start.
  /// Left inactive if `stop` says stop while the table is built (like the
  /// tour tables: a bound left out is still a bound).
  /// `exclude` (bit c): containers left out (a second, disjoint pattern
  /// over the containers the first left out); `min_slots`: fewer fit,
  /// inactive. `threads` (at most 2 used): the same table, filled by two
  /// threads at once (backwards()).
  void build(const Hierarchy& h, const std::vector<std::vector<std::vector<Block>>>& blocks, std::size_t max_entries,
             const Termination* stop = nullptr, std::uint32_t exclude = 0, std::size_t min_slots = 2,
             int threads = 1);
  bool active() const { return !slots_.empty(); }
  /// Bit c: container c is in P.
  std::uint32_t mask() const { return mask_; }
  std::size_t entries() const { return value_.size(); }
  /// P's containers, heaviest first.
  std::vector<int> containers() const {
    std::vector<int> c;
    for (const Slot& s : slots_) c.push_back(s.container);
    return c;
  }

  /// The least cost, counting P's container weight only, of finishing P's
  /// containers from key-place `at` with `progress` (plan indices). A plan
  /// index inside a block counts from the block's end: no more progress
  /// never costs less (so a lower bound), but only block ends are exact
  /// and consistent, which is why the search uses it with whole blocks.
  template <class Progress>
  double value(int at, const Progress& progress) const {
    std::size_t idx = 0;
    for (std::size_t j = 0; j < slots_.size(); ++j)
      idx += stride_[j] * static_cast<std::size_t>(slots_[j].digit[progress[slots_[j].container]]);
    return value_at(at, idx);
  }
  /// The outside coupling (docs/omega2.md, "P with the first outside
  /// arrival"): the least cost of the restricted problem with an extra
  /// weight W_max (build_outside) revealed at the robot's first arrival at
  /// any of `outside` key-places, that weight waiting for travel only.
  bool outside_active() const { return !value_outside_.empty(); }
  double outside_weight() const { return outside_weight_; }
  /// Builds that table (after build) for the key-places `outside` and the
  /// weight `weight`. Left inactive if `stop` says stop.
  void build_outside(const std::vector<int>& outside, double weight, const Termination* stop = nullptr,
                     int threads = 1);
  template <class Progress>
  double value_outside(int at, const Progress& progress) const {
    std::size_t idx = 0;
    for (std::size_t j = 0; j < slots_.size(); ++j)
      idx += stride_[j] * static_cast<std::size_t>(slots_[j].digit[progress[slots_[j].container]]);
    return outside_at(at, idx);
  }
  /// The same, by brute force (the tests).
  double solve_outside(int at, const std::vector<int>& progress) const;

  /// The same, by brute force over every interleaving of the blocks (the
  /// tests); `progress` at block ends.
  double solve(int at, const std::vector<int>& progress) const;

 private:
  struct Slot {
    int container, keyplace, steps;  ///< steps: blocks
    std::vector<Block> block;        ///< from the plan's start
    std::vector<int> digit;          ///< per plan index: blocks done (ended at or before it, rounded up)
  };
  /// fill(idx, digits) for every progress index, the last first: an entry
  /// reads only entries one block further (idx + stride_[j]). On two
  /// threads the indices split by the last slot's digit (stride_ back():
  /// blocks of indices), each thread a block in turn, reading the block
  /// above it (the other thread's) a batch behind it. False: `stop` said
  /// stop.
  template <class Fill>
  bool backwards(Fill&& fill, const Termination* stop, int threads) const;
  int next_blocks(std::size_t idx, const int* p, const std::vector<double>& table, double* after, int* steps) const;
  double value_at(int at, std::size_t idx) const;
  double outside_at(int at, std::size_t idx) const;
  double outside_step(int from, std::size_t idx, std::size_t j, int p) const;
  double step_value(int from, std::size_t idx, std::size_t j, int p) const;

  std::vector<Slot> slots_;
  std::vector<std::size_t> stride_;
  std::size_t states_ = 0;
  std::uint32_t mask_ = 0;
  std::vector<int> slot_at_;             ///< per key-place: a slot standing there, -1
  std::vector<std::vector<double>> travel_;
  std::vector<double> unrevealed_;  ///< per progress index: P's weight not yet revealed
  std::vector<double> value_;       ///< [slot * states + index]: cost-to-go with the robot at that slot's key-place
  std::vector<int> outside_;        ///< build_outside's key-places
  double outside_weight_ = 0;
  std::vector<double> value_outside_;  ///< as value_, with the outside weight not yet revealed
};

}  // namespace objsearch::omega2::detail
