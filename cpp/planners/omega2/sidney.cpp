#include "sidney.hpp"

namespace objsearch::omega2::detail {

std::vector<Block> sidney_blocks(const double* gain, const double* time, int m) {
  std::vector<Block> blocks;
  int i = 0;
  while (i < m) {
    double v = 0, t = 0, best = -1;
    int best_end = i + 1;
    for (int j = i; j < m; ++j) {
      v += gain[j];
      t += time[j];
      if (v / t > best) {
        best = v / t;
        best_end = j + 1;
      }
    }
    Block b{best, 0, 0, 0, best_end - i};
    for (int j = i; j < best_end; ++j) {
      b.time += time[j];
      b.gain += gain[j];
    }
    double left = b.gain;
    for (int j = i; j < best_end; ++j) {
      b.internal += left * time[j];
      left -= gain[j];
    }
    blocks.push_back(b);
    i = best_end;
  }
  return blocks;
}

}  // namespace objsearch::omega2::detail
