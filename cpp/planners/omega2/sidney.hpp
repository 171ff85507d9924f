#pragma once
// Sidney blocks (Sidney 1975): a chain of steps, each revealing weight and
// taking time, cut into the runs an optimal interleaving with other chains
// never splits: repeatedly the prefix of largest revealed weight per second.
// Internal to Omega^2.
#include <vector>

namespace objsearch::omega2::detail {

/// One Sidney block of a chain suffix: a run of steps of largest
/// revealed-weight-per-second, with its internal cost.
struct Block {
  double ratio, time, gain, internal;
  int steps;  ///< objects in the block (container blocks); no initialiser: scratch arrays stay uninitialised
};

/// The Sidney blocks of a chain of steps (gain and time each).
std::vector<Block> sidney_blocks(const double* gain, const double* time, int m);

}  // namespace objsearch::omega2::detail
