#pragma once
#include <cstddef>

namespace objsearch {

struct SearchStats {
  long long expanded = 0;
  long long generated = 0;
  long long reopened = 0;
  long long evaluated = 0;       ///< heuristic evaluations (the cheap bound's, when lazy)
  long long completed = 0;       ///< lazy: full heuristics computed when a state reached the top of OPEN
  long long discarded = 0;       ///< new states not stored: g + h at or above the upper bound
  long long rounds = 0;          ///< parallel rounds (best_first.hpp), on two threads
  std::size_t nodes = 0;         ///< states stored
  std::size_t memory_bytes = 0;  ///< estimate of the pool, table and heap
  double time_s = 0.0;
};

}  // namespace objsearch
