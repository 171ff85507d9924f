#pragma once
// Private: a table filled backwards (entry i reads only entries above it)
// whose entries split into `blocks` blocks of `size` such that an entry of
// block d reads only its own block and block d + 1, at the same offset or
// above (a digit of a mixed-radix index, the highest one: a subset's
// highest bit, a progress vector's last digit). On two threads each fills
// a block in turn, the next one down, a batch behind the other's block
// above; the table is the same as on one thread.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <thread>

#include "objsearch/search/termination.hpp"

namespace objsearch::detail {

/// fill(lo, hi) fills entries [lo, hi) of one block, the highest first;
/// each block is filled in batches from its top. False: `stop` said stop
/// (each thread polls its own copy, every batch).
template <class Fill>
bool fill_backwards(std::size_t blocks, std::size_t size, int threads, const Termination* stop, Fill&& fill) {
  constexpr std::size_t kBatch = 1024;
  // low[d]: block d is filled from low[d] to its top.
  std::unique_ptr<std::atomic<std::size_t>[]> low(new std::atomic<std::size_t>[blocks]);
  for (std::size_t d = 0; d < blocks; ++d) low[d].store((d + 1) * size, std::memory_order_relaxed);
  std::atomic<bool> abort{false};
  auto run = [&](std::size_t first, std::size_t step, const Termination* own) {
    for (std::size_t d = first + 1; d-- > 0;) {
      if ((first - d) % step) continue;
      for (std::size_t hi = (d + 1) * size, lo; hi > d * size; hi = lo) {
        lo = hi - std::min(hi - d * size, kBatch);
        // Block d + 1 filled down to lo + size: all this batch reads there.
        for (int spins = 0; d + 1 < blocks && low[d + 1].load(std::memory_order_acquire) > lo + size; ++spins) {
          if (abort.load(std::memory_order_relaxed)) return;
          if (spins > 64) std::this_thread::yield();
        }
        if (abort.load(std::memory_order_relaxed) || (own && own->check_now() != StopReason::none)) {
          abort.store(true, std::memory_order_relaxed);
          return;
        }
        fill(lo, hi);
        low[d].store(lo, std::memory_order_release);
      }
    }
  };
  if (threads < 2 || blocks < 2) {
    run(blocks - 1, 1, stop);
  } else {
    std::optional<Termination> second;
    if (stop) second.emplace(*stop);
    std::thread other([&] { run(blocks - 2, 2, second ? &*second : nullptr); });
    run(blocks - 1, 2, stop);
    other.join();
  }
  return !abort.load();
}

}  // namespace objsearch::detail
